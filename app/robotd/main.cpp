// waymarkd: the on-robot daemon (DESIGN.md §5). The logic lives in waymark_robotd_lib.
#include "base/input_error.hpp"
#include "daemon_options.hpp"
#include "robot_server.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_runtime_config.hpp"
#include "sim/sim_backend.hpp"
#include "unix_signals.hpp"

#include <QCoreApplication>
#include <opencv2/core/utility.hpp>

#include <cstdio>

int main(int argc, char** argv) {
    using namespace waymark;
    QCoreApplication app(argc, argv);
    // The event loop thread does the image work; OpenCV's worker threads only add latency when
    // the machine is busy (measured: 15x slower frames under load).
    cv::setNumThreads(0);
    QString error, helpText;
    bool help = false;
    const auto options = robotd::parseDaemonOptions(app.arguments(), error, help, helpText);
    if (help) {
        std::fputs(qPrintable(helpText), stdout);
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
    const RuntimeConfig config = runtimeConfigFor(scenario);
    auto runtime = std::make_unique<RobotRuntime>(
        std::make_unique<SimBackend>(scenario, scenario.seed), config);
    robotd::RobotServer server(std::move(runtime), *options);
    if (!server.listen(error)) {
        std::fprintf(stderr, "waymarkd: %s\n", qPrintable(error));
        return 1;
    }
    waymark::app::UnixSignals unixSignals;
    QObject::connect(&unixSignals, &waymark::app::UnixSignals::terminate, &app, [&](int sig) {
        server.log(QString("signal %1: shutting down").arg(sig));
        server.runtime().estop();
        app.quit();
    });
    return app.exec();
}
