#include "daemon_options.hpp"

#include <QCommandLineParser>
#include <QFile>

namespace waymark::robotd {

std::optional<DaemonOptions> parseDaemonOptions(const QStringList& arguments, QString& error,
                                                bool& help, QString& helpText) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "waymarkd: the Waymark robot core. Learns maps, accepts missions over TCP "
        "(docs/protocol.md) and navigates them. --sim runs the built-in simulated robot.");
    parser.addHelpOption();
    const QCommandLineOption sim("sim", "Simulate the robot of SCENARIO (a waymark-scenario file).",
                                 "SCENARIO");
    const QCommandLineOption listen("listen",
                                    "Address and port to listen on (default 127.0.0.1:7600; "
                                    "port 0 picks a free one).",
                                    "HOST:PORT");
    const QCommandLineOption tokenFile("token-file",
                                       "File holding the token clients must give "
                                       "(required beyond loopback).",
                                       "F");
    const QCommandLineOption speed("speed", "Simulated seconds per wall-clock second (default 1).",
                                   "X");
    const QCommandLineOption portFile("port-file", "Write the port actually bound to F.", "F");
    parser.addOptions({sim, listen, tokenFile, speed, portFile});
    helpText = parser.helpText();
    help = false;
    if (!parser.parse(arguments)) {
        error = parser.errorText();
        return std::nullopt;
    }
    if (parser.isSet("help")) {
        help = true;
        return std::nullopt;
    }
    if (!parser.positionalArguments().isEmpty()) {
        error = "unexpected argument " + parser.positionalArguments().front();
        return std::nullopt;
    }
    DaemonOptions o;
    if (!parser.isSet(sim)) {
        error = "no robot backend: give --sim SCENARIO.json (real robot drivers plug in through "
                "the RobotBackend interface, docs/robot-backends.md)";
        return std::nullopt;
    }
    o.scenario = parser.value(sim);
    if (parser.isSet(listen)) {
        const QString v = parser.value(listen);
        const int colon = v.lastIndexOf(':');
        bool ok = false;
        const uint port = colon > 0 ? v.mid(colon + 1).toUInt(&ok) : 0;
        QHostAddress address;
        if (colon <= 0 || !ok || port > 65535 || !address.setAddress(v.left(colon))) {
            error = "--listen: expected HOST:PORT with a numeric address, got \"" + v + "\"";
            return std::nullopt;
        }
        o.address = address;
        o.port = static_cast<quint16>(port);
    }
    if (parser.isSet(speed)) {
        bool ok = false;
        o.speed = parser.value(speed).toDouble(&ok);
        if (!ok || !(o.speed > 0) || o.speed > 1000) {
            error = "--speed: expected a number in (0, 1000], got \"" + parser.value(speed) + "\"";
            return std::nullopt;
        }
    }
    if (parser.isSet(tokenFile)) {
        o.tokenFile = parser.value(tokenFile);
        QFile f(o.tokenFile);
        if (!f.open(QIODevice::ReadOnly)) {
            error = "--token-file: " + o.tokenFile + ": " + f.errorString();
            return std::nullopt;
        }
        o.token = QString::fromUtf8(f.readAll()).trimmed();
        if (o.token.isEmpty()) {
            error = "--token-file: " + o.tokenFile + ": the file is empty";
            return std::nullopt;
        }
    }
    if (!o.address.isLoopback() && o.token.isEmpty()) {
        error = "listening beyond loopback (" + o.address.toString() +
                ") requires --token-file: anyone on the network could drive the robot";
        return std::nullopt;
    }
    o.portFile = parser.value(portFile);
    return o;
}

} // namespace waymark::robotd
