#pragma once

#include "base/tls_identity.hpp"

#include <QHostAddress>
#include <QSslConfiguration>
#include <QString>
#include <QStringList>

#include <optional>

namespace waymark::robotd {

// Where the packaged service reads its configuration (packaging/waymarkd.conf).
inline constexpr const char* kDefaultConfigFile = "/etc/waymark/waymarkd.conf";

// The command line of waymarkd (DESIGN.md §5), merged over its configuration file
// (docs/robot-service.md): an option on the command line wins over the file's key.
struct DaemonOptions {
    QString scenario; // --sim SCENARIO.json / sim_scenario
    QHostAddress address = QHostAddress::LocalHost;
    quint16 port = 7600; // 0: any free port (see --port-file)
    QString tokenFile;   // --token-file F / token_file
    QString token;       // read from tokenFile
    double speed = 1.0;  // --speed X / speed: simulated seconds per wall second
    QString portFile;    // --port-file F: the port actually bound is written there
    QString stateDir;    // --state-dir D / state_dir: the map and missions kept across restarts
    QString configFile;  // --config F, the file the keys came from (empty: none)
    bool checkConfig = false; // --check-config: validate, print the result, exit
    // Limits that keep one client from hurting the others (docs/protocol.md §4.6).
    int maxClients = 64;                    // --max-clients N / max_clients: connections at once
    qint64 maxQueueBytes = 8 * 1024 * 1024; // --max-queue BYTES / max_queue: unsent per client
    double helloTimeout = 10.0;             // --hello-timeout S / hello_timeout: s to say hello
    // TLS (docs/protocol.md §4.7): with a certificate and key every connection is encrypted.
    QString tlsCert, tlsKey;                    // --tls-cert F / tls_cert, --tls-key F / tls_key
    std::optional<TlsIdentity> tls;             // read from them
    std::optional<QSslConfiguration> tlsConfig; // the server's configuration built from them
    bool insecure = false; // --insecure / insecure = true: plain beyond loopback
};

// Parses waymarkd's arguments (and the configuration file --config names). Returns the
// options, or nothing with `error` set (usage, a bad value, a bad file; exit status 2) — or
// nothing with `error` empty and `output` set for --help and --version (exit status 0).
// A relative sim_scenario in the file is taken from `dataDir` (<prefix>/share/waymark).
std::optional<DaemonOptions> parseDaemonOptions(const QStringList& arguments, QString& error,
                                                QString& output,
                                                const QString& dataDir = QString());

// The installed data directory next to the program: <bin>/../share/waymark.
QString installedDataDir();

} // namespace waymark::robotd
