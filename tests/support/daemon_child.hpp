#pragma once

#include <string>
#include <sys/types.h>

namespace waymark::test_support {

// A `waymarkd --sim <scenario>` child on a free loopback port, for tests and benchmarks that
// speak to a real daemon. It ends with this process, even one killed (parent-death signal),
// and is stopped (SIGTERM, then reaped) when this object goes.
class DaemonChild {
  public:
    // Starts `daemon` on `scenario` at `speed` times real time; port() is empty when it did
    // not say its port within 6 s.
    DaemonChild(const std::string& daemon, const std::string& scenario, int speed);
    ~DaemonChild();
    DaemonChild(const DaemonChild&) = delete;
    DaemonChild& operator=(const DaemonChild&) = delete;

    // Returns "127.0.0.1:<port>", or "" when the daemon did not start.
    std::string address() const { return port_.empty() ? "" : "127.0.0.1:" + port_; }

  private:
    pid_t pid_ = -1;
    std::string port_;
};

} // namespace waymark::test_support
