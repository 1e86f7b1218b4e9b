// waymarkd: the on-robot daemon (DESIGN.md §5). The logic lives in waymark_robotd_lib.
#include "base/input_error.hpp"
#include "daemon_options.hpp"
#include "robot_server.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_runtime_config.hpp"
#include "sim/sim_backend.hpp"
#include "state_store.hpp"
#include "unix_signals.hpp"

#include <QCoreApplication>
#include <QFileInfo>
#include <opencv2/core/utility.hpp>

#include <cstdio>

namespace {

// --check-config: the options are valid and the scenario loads; says what the daemon would do.
int checkConfig(const waymark::robotd::DaemonOptions& o) {
    const QString from = o.configFile.isEmpty() ? QStringLiteral("the command line") : o.configFile;
    QString state = QStringLiteral("none (a restart forgets the map)");
    if (!o.stateDir.isEmpty()) {
        const QFileInfo dir(o.stateDir);
        if (dir.exists() && !dir.isDir()) {
            std::fprintf(stderr, "waymarkd: %s: state_dir %s is not a directory\n",
                         qPrintable(from), qPrintable(o.stateDir));
            return 2;
        }
        if (dir.exists() && !dir.isWritable()) {
            std::fprintf(stderr,
                         "waymarkd: %s: state_dir %s is not writable by this user (the service "
                         "runs as waymark; under ProtectSystem=strict a directory other than "
                         "/var/lib/waymark needs a ReadWritePaths= drop-in)\n",
                         qPrintable(from), qPrintable(o.stateDir));
            return 2;
        }
        state = o.stateDir + (dir.exists() ? QString() : QStringLiteral(" (created at start)"));
    }
    const std::string tls = o.tls        ? "certificate SHA-256 " + o.tls->fingerprint
                            : o.insecure ? std::string("none: plain TCP (--insecure)")
                                         : std::string("none: plain TCP");
    std::printf("waymarkd: %s is valid\n  listen    %s:%u (%s)\n  tls       %s\n  backend   sim, "
                "%s\n  speed     x%g\n  state     %s\n",
                qPrintable(from), qPrintable(o.address.toString()), unsigned(o.port),
                o.token.isEmpty() ? "no token" : "token required", tls.c_str(),
                qPrintable(o.scenario), o.speed, qPrintable(state));
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    using namespace waymark;
    QCoreApplication app(argc, argv);
    // The event loop thread does the image work; OpenCV's worker threads only add latency when
    // the machine is busy (measured: 15x slower frames under load).
    cv::setNumThreads(0);
    QString error, output;
    const auto options = robotd::parseDaemonOptions(app.arguments(), error, output);
    if (!options && error.isEmpty()) {
        std::fputs(qPrintable(output), stdout);
        return 0;
    }
    if (!options) {
        std::fprintf(stderr, "waymarkd: %s (see --help)\n", qPrintable(error));
        return 2;
    }
    Scenario scenario;
    try {
        scenario = loadScenario(options->scenario.toStdString());
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
    if (options->checkConfig)
        return checkConfig(*options);
    const RuntimeConfig config = runtimeConfigFor(scenario);
    const auto makeRuntime = [&] {
        return std::make_unique<RobotRuntime>(std::make_unique<SimBackend>(scenario, scenario.seed),
                                              config);
    };
    auto runtime = makeRuntime();
    robotd::StateStore state(options->stateDir);
    if (!state.open(error)) {
        std::fprintf(stderr, "waymarkd: %s\n", qPrintable(error));
        return 2;
    }
    QString restored;
    try {
        restored = state.restore(*runtime);
    } catch (const InputError& e) {
        // A robot that cannot read its state still serves: it starts without a map and keeps
        // the file for a person to look at.
        const QString kept = state.setAside();
        runtime = makeRuntime();
        if (kept.isEmpty()) {
            // Not even renamed: keep nothing rather than overwrite what a person must read.
            restored = QString("state unusable and not movable, the robot starts without a map "
                               "and keeps nothing this run: %1")
                           .arg(e.what());
            state = robotd::StateStore();
        } else {
            restored = QString("state unusable, the robot starts without a map (kept as %1): %2")
                           .arg(kept, e.what());
            state = robotd::StateStore(options->stateDir);
            state.restore(*runtime); // no file now: nothing to throw
        }
    }
    robotd::RobotServer server(std::move(runtime), *options, std::move(state));
    if (!restored.isEmpty())
        server.log(restored);
    if (!server.listen(error)) {
        std::fprintf(stderr, "waymarkd: %s\n", qPrintable(error));
        return 1;
    }
    waymark::app::UnixSignals unixSignals;
    QObject::connect(&unixSignals, &waymark::app::UnixSignals::terminate, &app, [&](int sig) {
        server.log(QString("signal %1: shutting down").arg(sig));
        server.runtime().estop();
        server.keepState();
        app.quit();
    });
    return app.exec();
}
