// ProtocolRoundTrip and MissionUpload/10000: a real waymarkd on loopback, spoken to with the
// CLI's blocking client. The daemon is started once per process and learns the tiny scenario.
#include "base/sha256.hpp"
#include "robot_client.hpp"
#include "route/route.hpp"

#include <benchmark/benchmark.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace {

using namespace waymark;

// A waymarkd child process on a free loopback port.
struct Daemon {
    pid_t pid = -1;
    std::string port;
    nlohmann::ordered_json map;

    Daemon() {
        const std::string portFile = "/tmp/waymark-bench-port-" + std::to_string(::getpid());
        std::remove(portFile.c_str());
        const pid_t parent = ::getpid();
        pid = ::fork();
        if (pid == 0) {
            // The daemon ends with the benchmark, even one killed (parent-death signal).
            ::prctl(PR_SET_PDEATHSIG, SIGTERM);
            if (::getppid() != parent)
                ::_exit(1);
            std::freopen("/dev/null", "w", stderr);
            ::execl(WAYMARKD_PATH, "waymarkd", "--sim",
                    WAYMARK_SOURCE_DIR "/tests/cli/data/tiny.scenario.json", "--listen",
                    "127.0.0.1:0", "--port-file", portFile.c_str(), "--speed", "200", nullptr);
            ::_exit(127);
        }
        for (int i = 0; i < 300 && port.empty(); ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            std::ifstream f(portFile);
            std::getline(f, port);
        }
        std::remove(portFile.c_str());
    }
    ~Daemon() {
        if (pid > 0) {
            ::kill(pid, SIGTERM);
            ::waitpid(pid, nullptr, 0);
        }
    }
};

Daemon& daemon() {
    static Daemon d;
    return d;
}

std::unique_ptr<cli::RobotClient> controller() {
    auto c = std::make_unique<cli::RobotClient>("127.0.0.1:" + daemon().port);
    c->request(
        protocol::Hello{protocol::kProtocolVersion, "bench", protocol::Role::Controller, {}});
    return c;
}

void ProtocolRoundTrip(benchmark::State& state) {
    if (daemon().port.empty())
        return state.SkipWithError("waymarkd did not start");
    auto c = std::make_unique<cli::RobotClient>("127.0.0.1:" + daemon().port);
    c->request(protocol::Hello{protocol::kProtocolVersion, "bench", protocol::Role::Observer, {}});
    for (auto _ : state)
        benchmark::DoNotOptimize(c->request(protocol::StatusRequest{}));
}
BENCHMARK(ProtocolRoundTrip)->Unit(benchmark::kMicrosecond);

void MissionUpload(benchmark::State& state) {
    if (daemon().port.empty())
        return state.SkipWithError("waymarkd did not start");
    auto c = controller();
    if (daemon().map.is_null()) {
        c->request(protocol::LearnStart{"lights", {}});
        c->request(protocol::LearnTour{{"A", "B", "C", "B"}});
        c->waitEvent([](const protocol::Event& e) {
            const auto* learn = std::get_if<protocol::LearnEvent>(&e);
            return learn && learn->state == "tour-done";
        });
        c->request(protocol::LearnStop{});
        daemon().map = protocol::parseMapGetReply(c->request(protocol::MapGet{}).fields).map;
    }
    Mission m;
    m.map_id = daemon().map["map_id"];
    m.name = "bench";
    const auto steps = static_cast<int>(state.range(0));
    for (int i = 0; i < steps; ++i)
        m.steps.push_back(SegmentStep{{0.1 * i, 0.0}, {0.1 * (i + 1), 0.0}, std::nullopt, {}});
    const std::string text = missionToJson(m).dump();
    const std::string digest = sha256Hex(text);
    for (auto _ : state)
        benchmark::DoNotOptimize(c->request(protocol::MissionUpload{text, digest}));
    state.counters["bytes"] = static_cast<double>(text.size());
}
BENCHMARK(MissionUpload)->Arg(10000)->Unit(benchmark::kMillisecond);

} // namespace
