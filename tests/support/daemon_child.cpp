#include "daemon_child.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace waymark::test_support {

DaemonChild::DaemonChild(const std::string& daemon, const std::string& scenario, int speed) {
    static int started = 0;
    const std::string portFile =
        "/tmp/waymark-daemon-port-" + std::to_string(::getpid()) + "-" + std::to_string(started++);
    std::remove(portFile.c_str());
    const std::string speedText = std::to_string(speed);
    const pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (::getppid() != parent) // the parent died before prctl
            ::_exit(1);
        std::freopen("/dev/null", "w", stderr);
        ::execl(daemon.c_str(), "waymarkd", "--sim", scenario.c_str(), "--listen", "127.0.0.1:0",
                "--port-file", portFile.c_str(), "--speed", speedText.c_str(), nullptr);
        ::_exit(127);
    }
    // Waiting for the port file is start-up, not a timing assertion: 6 s is far above need.
    for (int i = 0; i < 300 && port_.empty(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        std::ifstream f(portFile);
        std::getline(f, port_);
    }
    std::remove(portFile.c_str());
}

DaemonChild::~DaemonChild() {
    if (pid_ > 0) {
        ::kill(pid_, SIGTERM);
        ::waitpid(pid_, nullptr, 0);
    }
}

} // namespace waymark::test_support
