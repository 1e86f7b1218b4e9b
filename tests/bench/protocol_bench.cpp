// ProtocolRoundTrip and MissionUpload/10000: a real waymarkd on loopback, spoken to with the
// CLI's blocking client. The daemon is started once per process and learns the tiny scenario.
#include "base/sha256.hpp"
#include "daemon_child.hpp"
#include "protocol/learn_events.hpp"
#include "robot_client.hpp"
#include "route/route.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

namespace {

using namespace waymark;

// The daemon, learned map cached once per process.
struct Daemon {
    test_support::DaemonChild child{WAYMARKD_PATH,
                                    WAYMARK_SOURCE_DIR "/tests/cli/data/tiny.scenario.json", 200};
    std::string port = child.address();
    nlohmann::ordered_json map;
};

Daemon& daemon() {
    static Daemon d;
    return d;
}

std::unique_ptr<cli::RobotClient> controller() {
    auto c = std::make_unique<cli::RobotClient>(daemon().port);
    c->request(
        protocol::Hello{protocol::kProtocolVersion, "bench", protocol::Role::Controller, {}});
    return c;
}

void ProtocolRoundTrip(benchmark::State& state) {
    if (daemon().port.empty())
        return state.SkipWithError("waymarkd did not start");
    auto c = std::make_unique<cli::RobotClient>(daemon().port);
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
            return learn && learn->state == protocol::kLearnTourDone;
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
