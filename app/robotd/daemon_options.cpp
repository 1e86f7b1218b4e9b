#include "daemon_options.hpp"

#include "daemon_config.hpp"

#include "base/input_error.hpp"
#include "secret_file.hpp"
#include "version_text.hpp"

#include "tls_server.hpp"
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <QSslCertificate>
#include <QSslKey>
#include <QSslSocket>

namespace waymark::robotd {

namespace {

// Each value is checked by one function, whether it came from the command line or the file;
// `what` names where it came from in the message.
bool setListen(DaemonOptions& o, const QString& v, const QString& what, QString& error) {
    const int colon = v.lastIndexOf(':');
    bool ok = false;
    const uint port = colon > 0 ? v.mid(colon + 1).toUInt(&ok) : 0;
    QHostAddress address;
    if (colon <= 0 || !ok || port > 65535 || !address.setAddress(v.left(colon))) {
        error = what + ": expected HOST:PORT with a numeric address, got \"" + v + "\"";
        return false;
    }
    o.address = address;
    o.port = static_cast<quint16>(port);
    return true;
}

bool setSpeed(DaemonOptions& o, const QString& v, const QString& what, QString& error) {
    bool ok = false;
    o.speed = v.toDouble(&ok);
    if (!ok || !(o.speed > 0) || o.speed > 1000) {
        error = what + ": expected a number in (0, 1000], got \"" + v + "\"";
        return false;
    }
    return true;
}

bool setMaxClients(DaemonOptions& o, const QString& v, const QString& what, QString& error) {
    bool ok = false;
    o.maxClients = v.toInt(&ok);
    if (!ok || o.maxClients < 2 || o.maxClients > 10000) {
        error = what +
                ": expected a whole number from 2 to 10000 (one slot is kept for the "
                "controller), got \"" +
                v + "\"";
        return false;
    }
    return true;
}

bool setMaxQueue(DaemonOptions& o, const QString& v, const QString& what, QString& error) {
    bool ok = false;
    o.maxQueueBytes = v.toLongLong(&ok);
    if (!ok || o.maxQueueBytes < 65536 || o.maxQueueBytes > (qint64(1) << 32)) {
        error = what + ": expected a byte count from 65536 to 4294967296, got \"" + v + "\"";
        return false;
    }
    return true;
}

bool setHelloTimeout(DaemonOptions& o, const QString& v, const QString& what, QString& error) {
    bool ok = false;
    o.helloTimeout = v.toDouble(&ok);
    if (!ok || !(o.helloTimeout >= 0.1) || o.helloTimeout > 3600) {
        error = what + ": expected seconds from 0.1 to 3600, got \"" + v + "\"";
        return false;
    }
    return true;
}

bool readToken(DaemonOptions& o, const QString& what, QString& error) {
    const auto token = app::readSecretFile(o.tokenFile, what, error);
    if (token)
        o.token = *token;
    return token.has_value();
}

bool setInsecure(DaemonOptions& o, const QString& v, const QString& what, QString& error) {
    if (v != "true" && v != "false") {
        error = what + ": expected true or false, got \"" + v + "\"";
        return false;
    }
    o.insecure = v == "true";
    return true;
}

// Reads the certificate and key; both or neither must be given.
bool readTls(DaemonOptions& o, QString& error) {
    if (o.tlsCert.isEmpty() && o.tlsKey.isEmpty())
        return true;
    if (o.tlsCert.isEmpty() || o.tlsKey.isEmpty()) {
        error = o.tlsCert.isEmpty() ? "--tls-key needs --tls-cert (or tls_cert)"
                                    : "--tls-cert needs --tls-key (or tls_key)";
        return false;
    }
    if (!QSslSocket::supportsSsl()) {
        error = "--tls-cert: this Qt has no TLS backend (" + QSslSocket::sslLibraryVersionString() +
                ")";
        return false;
    }
    try {
        o.tls = loadTlsIdentity(o.tlsCert.toStdString(), o.tlsKey.toStdString());
    } catch (const InputError& e) {
        error = QString::fromStdString(e.what());
        return false;
    }
    // Qt parses the files again to serve them: refuse now what it would not read, and keep
    // what it read so the server uses the very objects checked here.
    const QSslKey key(QByteArray::fromStdString(o.tls->key_pem),
                      o.tls->key_algorithm == "ec" ? QSsl::Ec : QSsl::Rsa, QSsl::Pem);
    const QSslCertificate cert(QByteArray::fromStdString(o.tls->certificate_pem), QSsl::Pem);
    if (key.isNull() || cert.isNull()) {
        error = (key.isNull() ? o.tlsKey : o.tlsCert) + ": Qt's TLS backend cannot read it";
        o.tls.reset();
        return false;
    }
    o.tlsConfig = serverTlsConfiguration(cert, key);
    return true;
}

// Applies the configuration file's entries to `o`.
bool applyConfig(DaemonOptions& o, const QString& path, const QString& dataDir, QString& error) {
    const auto entries = readDaemonConfig(path, error);
    if (!entries)
        return false;
    for (const ConfigEntry& e : *entries) {
        const QString what = path + ":" + QString::number(e.line) + ": " + e.key;
        if (e.key == "listen") {
            if (!setListen(o, e.value, what, error))
                return false;
        } else if (e.key == "speed") {
            if (!setSpeed(o, e.value, what, error))
                return false;
        } else if (e.key == "backend") {
            if (e.value != "sim") {
                error = what + ": \"" + e.value +
                        "\" is not a backend of this build (known: sim; real robot drivers plug "
                        "in through the RobotBackend interface, docs/robot-backends.md)";
                return false;
            }
        } else if (e.key == "sim_scenario") {
            o.scenario = QFileInfo(e.value).isRelative() && !dataDir.isEmpty()
                             ? QDir(dataDir).filePath(e.value)
                             : e.value;
        } else if (e.key == "token_file") {
            o.tokenFile = e.value;
        } else if (e.key == "state_dir") {
            o.stateDir = e.value;
        } else if (e.key == "max_clients") {
            if (!setMaxClients(o, e.value, what, error))
                return false;
        } else if (e.key == "max_queue") {
            if (!setMaxQueue(o, e.value, what, error))
                return false;
        } else if (e.key == "hello_timeout") {
            if (!setHelloTimeout(o, e.value, what, error))
                return false;
        } else if (e.key == "tls_cert") {
            o.tlsCert = e.value;
        } else if (e.key == "tls_key") {
            o.tlsKey = e.value;
        } else if (e.key == "insecure") {
            if (!setInsecure(o, e.value, what, error))
                return false;
        }
    }
    return true;
}

} // namespace

QString installedDataDir() {
    return QDir::cleanPath(QCoreApplication::applicationDirPath() + "/../share/waymark");
}

std::optional<DaemonOptions> parseDaemonOptions(const QStringList& arguments, QString& error,
                                                QString& output, const QString& dataDir) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "waymarkd: the Waymark robot core. Learns maps, accepts missions over TCP "
        "(docs/protocol.md) and navigates them. --sim runs the built-in simulated robot.");
    parser.addHelpOption();
    const QCommandLineOption version("version", "Print the version and the git commit.");
    const QCommandLineOption config("config",
                                    "Read the settings from F (key = value lines; options given "
                                    "here win). The service uses /etc/waymark/waymarkd.conf.",
                                    "F");
    const QCommandLineOption checkConfig(
        "check-config",
        "Validate the configuration (the --config file, else /etc/waymark/waymarkd.conf unless "
        "--sim is given, and the options) and the scenario it names, print the result and "
        "exit.");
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
    const QCommandLineOption stateDir(
        "state-dir",
        "Keep the current map and the stored missions in D (written atomically after each "
        "change, read back at start), so a restart or a crash loses nothing learned.",
        "D");
    const QCommandLineOption maxClients(
        "max-clients",
        "At most N connections at once (default 64); observers get N - 1, the last is the "
        "controller's.",
        "N");
    const QCommandLineOption maxQueue(
        "max-queue",
        "At most BYTES unsent to one client (default 8388608): a slower observer is dropped, "
        "the controller's telemetry thinned.",
        "BYTES");
    const QCommandLineOption helloTimeout(
        "hello-timeout",
        "Close a connection that has not said hello within S seconds (default 10).", "S");
    const QCommandLineOption tlsCert(
        "tls-cert",
        "Serve TLS with the PEM certificate F (with --tls-key); clients pin its fingerprint.", "F");
    const QCommandLineOption tlsKey("tls-key", "The certificate's unencrypted PEM private key.",
                                    "F");
    const QCommandLineOption insecure(
        "insecure", "Allow a plain (unencrypted) listener beyond loopback: the token and "
                    "missions then travel in clear text.");
    parser.addOptions({version, config, checkConfig, sim, listen, tokenFile, speed, portFile,
                       stateDir, maxClients, maxQueue, helloTimeout, tlsCert, tlsKey, insecure});
    const QString exitStatus = "\nExit status: 0 done (or the configuration is valid), 1 the "
                               "address cannot be bound, 2 bad usage, configuration or "
                               "scenario.\n";
    if (!parser.parse(arguments)) {
        error = parser.errorText();
        return std::nullopt;
    }
    if (parser.isSet("help")) {
        output = parser.helpText() + exitStatus;
        return std::nullopt;
    }
    if (parser.isSet(version)) {
        output = app::versionText(QStringLiteral("waymarkd")) + "\n";
        return std::nullopt;
    }
    if (!parser.positionalArguments().isEmpty()) {
        error = "unexpected argument " + parser.positionalArguments().front();
        return std::nullopt;
    }
    DaemonOptions o;
    o.checkConfig = parser.isSet(checkConfig);
    // --check-config alone checks the service's file; with --sim it checks the command line.
    const bool serviceFile = o.checkConfig && !parser.isSet(sim);
    o.configFile = parser.isSet(config) ? parser.value(config)
                   : serviceFile        ? QString::fromLatin1(kDefaultConfigFile)
                                        : QString();
    if (!o.configFile.isEmpty() &&
        !applyConfig(o, o.configFile, dataDir.isEmpty() ? installedDataDir() : dataDir, error))
        return std::nullopt;
    if (parser.isSet(sim))
        o.scenario = parser.value(sim);
    if (o.scenario.isEmpty()) {
        error = "no robot backend: give --sim SCENARIO.json or sim_scenario in the configuration "
                "(real robot drivers plug in through the RobotBackend interface, "
                "docs/robot-backends.md)";
        return std::nullopt;
    }
    if (parser.isSet(listen) && !setListen(o, parser.value(listen), "--listen", error))
        return std::nullopt;
    if (parser.isSet(speed) && !setSpeed(o, parser.value(speed), "--speed", error))
        return std::nullopt;
    if (parser.isSet(tokenFile))
        o.tokenFile = parser.value(tokenFile);
    if (!o.tokenFile.isEmpty() &&
        !readToken(o, parser.isSet(tokenFile) ? "--token-file" : "token_file", error))
        return std::nullopt;
    if (!o.address.isLoopback() && o.token.isEmpty()) {
        error = "listening beyond loopback (" + o.address.toString() +
                ") requires --token-file: anyone on the network could drive the robot";
        return std::nullopt;
    }
    if (parser.isSet(tlsCert))
        o.tlsCert = parser.value(tlsCert);
    if (parser.isSet(tlsKey))
        o.tlsKey = parser.value(tlsKey);
    if (parser.isSet(insecure))
        o.insecure = true;
    if (!readTls(o, error))
        return std::nullopt;
    if (!o.address.isLoopback() && !o.tls && !o.insecure) {
        error = "listening beyond loopback (" + o.address.toString() +
                ") without TLS sends the token and missions in clear text: give --tls-cert and "
                "--tls-key, or --insecure on a network you trust";
        return std::nullopt;
    }
    if (parser.isSet(stateDir))
        o.stateDir = parser.value(stateDir);
    if (parser.isSet(maxClients) &&
        !setMaxClients(o, parser.value(maxClients), "--max-clients", error))
        return std::nullopt;
    if (parser.isSet(maxQueue) && !setMaxQueue(o, parser.value(maxQueue), "--max-queue", error))
        return std::nullopt;
    if (parser.isSet(helloTimeout) &&
        !setHelloTimeout(o, parser.value(helloTimeout), "--hello-timeout", error))
        return std::nullopt;
    o.portFile = parser.value(portFile);
    return o;
}

} // namespace waymark::robotd
