// waymark-load: the soak of issue 17 (docs/testing.md "Soak"). Starts `waymarkd --sim` (or uses
// a running one), then runs one controller, N observers and a malformed client against it for a
// bounded time and reports telemetry rates, reply latencies, missions and the daemon's memory.
// Exit status: 0 every check passed, 1 a check failed, 2 bad usage.
#include "child_process.hpp"
#include "load_run.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>

#include <cstdio>
#include <fstream>

using namespace waymark;

namespace {

int usage(const QString& message) {
    std::fprintf(stderr, "waymark-load: %s (see --help)\n", qPrintable(message));
    return 2;
}

// Reads the scenario's learning tour (a lights scenario: learn.tour).
std::vector<std::string> readTour(const QString& path, QString& error) {
    std::ifstream in(path.toStdString());
    const auto j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.contains("learn") || !j["learn"].contains("tour")) {
        error = path + ": expected a lights scenario with learn.tour";
        return {};
    }
    return j["learn"]["tour"].get<std::vector<std::string>>();
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "waymark-load: one controller driving missions back to back, N observers on telemetry "
        "that reconnect at random, and a client sending malformed frames, against waymarkd.");
    parser.addHelpOption();
    const QCommandLineOption daemon(
        "daemon", "Start this waymarkd --sim on SCENARIO (ends with us).", "PATH");
    const QCommandLineOption robot("robot", "Use the waymarkd already at HOST:PORT instead.",
                                   "HOST:PORT");
    const QCommandLineOption pid("pid", "With --robot: the daemon's pid, for its memory.", "PID");
    const QCommandLineOption scenario("scenario", "The lights scenario (its tour is learned).",
                                      "FILE");
    const QCommandLineOption speed("speed", "The started daemon's --speed (default 20).", "X",
                                   "20");
    const QCommandLineOption token("token-file", "The robot's token.", "F");
    const QCommandLineOption observers("observers", "Observers (default 50).", "N", "50");
    const QCommandLineOption duration("duration", "Seconds (default 60).", "S", "60");
    const QCommandLineOption rate("rate", "Telemetry Hz per observer (default 10).", "HZ", "10");
    const QCommandLineOption reconnect(
        "reconnect-mean", "Mean seconds between an observer's reconnects (default 20).", "S", "20");
    const QCommandLineOption maxLatency("max-latency-ms",
                                        "Fail when a controller reply takes longer (default 2000).",
                                        "MS", "2000");
    const QCommandLineOption maxGrowth(
        "max-rss-growth-pct", "Fail when the daemon's memory grows more (default: no check).",
        "PCT");
    const QCommandLineOption seed("seed", "Random seed (default 1).", "N", "1");
    const QCommandLineOption report("report", "Write the report (JSON) to F.", "F");
    parser.addOptions({daemon, robot, pid, scenario, speed, token, observers, duration, rate,
                       reconnect, maxLatency, maxGrowth, seed, report});
    parser.process(app);

    load::LoadOptions o;
    if (!parser.isSet(scenario))
        return usage("--scenario is required (its tour is learned)");
    QString error;
    o.tour = readTour(parser.value(scenario), error);
    if (o.tour.empty())
        return usage(error);
    bool ok1 = false, ok2 = false, ok3 = false, ok4 = false, ok5 = false, ok6 = false;
    o.observers = parser.value(observers).toInt(&ok1);
    o.durationS = parser.value(duration).toDouble(&ok2);
    o.telemetryHz = parser.value(rate).toDouble(&ok3);
    o.reconnectMeanS = parser.value(reconnect).toDouble(&ok4);
    o.maxControllerLatencyMs = parser.value(maxLatency).toDouble(&ok5);
    o.seed = parser.value(seed).toUInt(&ok6);
    if (!ok1 || o.observers < 0 || !ok2 || !(o.durationS >= 5) || !ok3 || !(o.telemetryHz > 0) ||
        o.telemetryHz > 50 || !ok4 || !(o.reconnectMeanS > 0) || !ok5 || !ok6)
        return usage("bad number: --observers >= 0, --duration >= 5, 0 < --rate <= 50, "
                     "--reconnect-mean > 0, --max-latency-ms, --seed");
    if (parser.isSet(token)) {
        QFile f(parser.value(token));
        if (!f.open(QIODevice::ReadOnly))
            return usage(parser.value(token) + ": " + f.errorString());
        o.token = QString::fromUtf8(f.readAll()).trimmed();
    }

    // The started daemon's connection cap leaves room beyond the observers and the controller:
    // the malformed client's random-byte connections wait out the 10 s hello timeout (up to 4
    // at once), and a reconnecting observer's old connection may not be gone yet. With only 8
    // spare, a 30-minute soak saw 7 connections refused with too-many-clients.
    QProcess child;
    QTemporaryDir dir;
    if (parser.isSet(daemon) == parser.isSet(robot))
        return usage("give --daemon PATH or --robot HOST:PORT");
    if (parser.isSet(daemon)) {
        const QString portFile = dir.filePath("port");
        app::endWithParent(child);
        child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        child.start(parser.value(daemon),
                    {"--sim", parser.value(scenario), "--listen", "127.0.0.1:0", "--port-file",
                     portFile, "--speed", parser.value(speed), "--max-clients",
                     QString::number(o.observers + 40)});
        // Start-up, not a measurement: a sanitized daemon may take seconds.
        for (int i = 0; i < 600 && o.port == 0; ++i) {
            if (child.state() == QProcess::NotRunning)
                break;
            QThread::msleep(100);
            QFile f(portFile);
            if (f.open(QIODevice::ReadOnly))
                o.port = static_cast<quint16>(f.readAll().trimmed().toUInt());
        }
        if (o.port == 0) {
            std::fprintf(stderr, "waymark-load: the daemon did not start\n");
            return 1;
        }
        o.daemonPid = child.processId();
    } else {
        const QString hp = parser.value(robot);
        const int colon = hp.lastIndexOf(':');
        o.host = hp.left(colon);
        o.port = static_cast<quint16>(hp.mid(colon + 1).toUInt());
        if (colon <= 0 || o.port == 0)
            return usage("--robot: expected HOST:PORT, got " + hp);
        o.daemonPid = parser.value(pid).toLongLong();
    }

    load::LoadRun run(o);
    int status = 0;
    QObject::connect(&run, &load::LoadRun::finished, &app, [&](const nlohmann::ordered_json& r) {
        nlohmann::ordered_json out = r;
        if (parser.isSet(maxGrowth) &&
            out["daemon"]["rss_growth_pct"].get<double>() > parser.value(maxGrowth).toDouble())
            out["failures"].push_back("the daemon's memory grew more than " +
                                      parser.value(maxGrowth).toStdString() + " %");
        if (parser.isSet(report)) {
            std::ofstream f(parser.value(report).toStdString());
            f << out.dump(2) << "\n";
        }
        std::printf("%s\n", out.dump(2).c_str());
        status = out["failures"].empty() ? 0 : 1;
        app.quit();
    });
    run.start();
    app.exec();
    if (child.state() != QProcess::NotRunning) {
        child.terminate();
        child.waitForFinished(10000);
    }
    return status;
}
