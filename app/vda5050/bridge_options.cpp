#include "bridge_options.hpp"

#include "base/input_error.hpp"
#include "secret_file.hpp"
#include "version_text.hpp"

#include <QCommandLineParser>
#include <QUrl>

namespace waymark::vda5050 {
namespace {

bool positiveNumber(const QString& text, const QString& what, double min, double& out,
                    QString& error) {
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !(v >= min) || v > 1e6) {
        error =
            what + ": expected a number from " + QString::number(min) + ", got \"" + text + "\"";
        return false;
    }
    out = v;
    return true;
}

} // namespace

std::optional<BridgeOptions> parseBridgeOptions(const QStringList& arguments, QString& error,
                                                QString& output) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "waymark-vda5050: one Waymark robot as a VDA 5050 2.0 vehicle. Orders from a fleet "
        "manager (over an MQTT broker) are driven by waymarkd; its progress is published as the "
        "vehicle's state (docs/vda5050.md).");
    parser.addHelpOption();
    const QCommandLineOption version("version", "Print the version and the git commit.");
    const QCommandLineOption broker("broker",
                                    "The MQTT broker: mqtt://HOST:PORT, or mqtts://HOST:PORT "
                                    "for TLS (default mqtt://127.0.0.1:1883).",
                                    "URL");
    const QCommandLineOption mqttUser("mqtt-user", "The broker's user name.", "NAME");
    const QCommandLineOption mqttPassword("mqtt-password-file", "File holding the password.", "F");
    const QCommandLineOption mqttCa("mqtt-ca",
                                    "With mqtts: the authority that signed the broker's "
                                    "certificate (default: the system's).",
                                    "F");
    const QCommandLineOption robot("robot", "The robot's waymarkd (default 127.0.0.1:7600).",
                                   "HOST:PORT");
    const QCommandLineOption tokenFile("token-file", "File holding the robot's token.", "F");
    const QCommandLineOption robotTls("robot-tls",
                                      "The robot serves TLS; its certificate must be in the "
                                      "known-robots list.");
    const QCommandLineOption knownRobots("known-robots", "The list of trusted robots.", "F");
    const QCommandLineOption userMap("user-map",
                                     "The user map (waymark-user-map) node positions are given "
                                     "in; its robot_map_id is the order's mapId. Required.",
                                     "F");
    const QCommandLineOption manufacturer("manufacturer",
                                          "The manufacturer topic level (default Waymark).", "M");
    const QCommandLineOption serial("serial",
                                    "The vehicle's serial number (topic level). "
                                    "Required.",
                                    "S");
    const QCommandLineOption interfaceName("interface", "The interface name (default uagv).",
                                           "NAME");
    const QCommandLineOption stateInterval(
        "state-interval", "Publish the state at least every S seconds (default 30).", "S");
    const QCommandLineOption visualization(
        "visualization-hz", "Rate of the visualization topic (default 1; 0: off).", "HZ");
    parser.addOptions({version, broker, mqttUser, mqttPassword, mqttCa, robot, tokenFile, robotTls,
                       knownRobots, userMap, manufacturer, serial, interfaceName, stateInterval,
                       visualization});
    if (!parser.parse(arguments)) {
        error = parser.errorText();
        return std::nullopt;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        output = parser.helpText() +
                 "\nExit status: 0 stopped by SIGTERM or SIGINT (OFFLINE published), 1 the MQTT "
                 "client cannot start, 2 bad usage or an unreadable user map, token or password "
                 "file.\n";
        return std::nullopt;
    }
    if (parser.isSet(version)) {
        output = app::versionText(QStringLiteral("waymark-vda5050")) + '\n';
        return std::nullopt;
    }
    if (!parser.positionalArguments().isEmpty()) {
        error = "unexpected argument " + parser.positionalArguments().front();
        return std::nullopt;
    }
    BridgeOptions o;
    const QString url =
        parser.isSet(broker) ? parser.value(broker) : QStringLiteral("mqtt://127.0.0.1:1883");
    const QUrl u(url, QUrl::StrictMode);
    if (!u.isValid() || (u.scheme() != "mqtt" && u.scheme() != "mqtts") || u.host().isEmpty() ||
        !(u.path().isEmpty() || u.path() == "/")) {
        error = "--broker: expected mqtt://HOST:PORT or mqtts://HOST:PORT, got \"" + url + "\"";
        return std::nullopt;
    }
    o.mqtt.host = u.host();
    o.mqtt.tls = u.scheme() == "mqtts";
    o.mqtt.port = u.port(o.mqtt.tls ? 8883 : 1883);
    if (parser.isSet(mqttUser))
        o.mqtt.username = parser.value(mqttUser);
    if (parser.isSet(mqttPassword)) {
        const auto s =
            app::readSecretFile(parser.value(mqttPassword), "--mqtt-password-file", error);
        if (!s)
            return std::nullopt;
        o.mqtt.password = *s;
    }
    if (parser.isSet(mqttCa))
        o.mqtt.caFile = parser.value(mqttCa);
    const QString r = parser.isSet(robot) ? parser.value(robot) : QStringLiteral("127.0.0.1:7600");
    const int colon = r.lastIndexOf(':');
    bool portOk = false;
    const int port = colon > 0 ? r.mid(colon + 1).toInt(&portOk) : 0;
    if (colon <= 0 || !portOk || port < 1 || port > 65535) {
        error = "--robot: expected HOST:PORT, got \"" + r + "\"";
        return std::nullopt;
    }
    o.robotHost = r.left(colon);
    o.robotPort = quint16(port);
    if (parser.isSet(tokenFile)) {
        const auto s = app::readSecretFile(parser.value(tokenFile), "--token-file", error);
        if (!s)
            return std::nullopt;
        o.robotToken = *s;
    }
    o.robotTls = parser.isSet(robotTls);
    if (parser.isSet(knownRobots))
        o.knownRobots = parser.value(knownRobots);
    if (!parser.isSet(userMap)) {
        error = "--user-map is required: node positions are given in the user map's frame";
        return std::nullopt;
    }
    try {
        o.userMap = loadUserMap(parser.value(userMap).toStdString());
    } catch (const std::exception& e) {
        error = QStringLiteral("--user-map: ") + e.what();
        return std::nullopt;
    }
    if (!parser.isSet(serial)) {
        error = "--serial is required: it names the vehicle's topics";
        return std::nullopt;
    }
    o.vehicle.serial_number = parser.value(serial).toStdString();
    if (parser.isSet(manufacturer))
        o.vehicle.manufacturer = parser.value(manufacturer).toStdString();
    if (parser.isSet(interfaceName))
        o.vehicle.interface_name = parser.value(interfaceName).toStdString();
    for (const auto& [what, level] :
         {std::pair<QString, std::string>{"--serial", o.vehicle.serial_number},
          {"--manufacturer", o.vehicle.manufacturer},
          {"--interface", o.vehicle.interface_name}})
        if (const std::string problem = vda::topicLevelProblem(level); !problem.empty()) {
            error = what + ": \"" + QString::fromStdString(level) + "\" " +
                    QString::fromStdString(problem);
            return std::nullopt;
        }
    if (parser.isSet(stateInterval) &&
        !positiveNumber(parser.value(stateInterval), "--state-interval", 0.1, o.stateIntervalS,
                        error))
        return std::nullopt;
    if (o.stateIntervalS > 30.0) {
        error = "--state-interval: at most 30 s (VDA 5050 §6.10)";
        return std::nullopt;
    }
    if (parser.isSet(visualization) &&
        !positiveNumber(parser.value(visualization), "--visualization-hz", 0.0, o.visualizationHz,
                        error))
        return std::nullopt;
    o.mqtt.clientId = QString::fromStdString("waymark-vda5050-" + o.vehicle.manufacturer + "-" +
                                             o.vehicle.serial_number);
    return o;
}

} // namespace waymark::vda5050
