#pragma once

#include <QHostAddress>
#include <QString>
#include <QStringList>

#include <optional>

namespace waymark::robotd {

// The command line of waymarkd (DESIGN.md §5).
struct DaemonOptions {
    QString scenario; // --sim SCENARIO.json
    QHostAddress address = QHostAddress::LocalHost;
    quint16 port = 7600; // 0: any free port (see --port-file)
    QString tokenFile;   // --token-file F
    QString token;       // read from tokenFile
    double speed = 1.0;  // --speed X: simulated seconds per wall second
    QString portFile;    // --port-file F: the port actually bound is written there
};

// Parses waymarkd's arguments. Returns the options, or nothing with `error` set (usage or a
// bad value; exit status 2) — or with `error` empty and `help` true when --help was asked.
std::optional<DaemonOptions> parseDaemonOptions(const QStringList& arguments, QString& error,
                                                bool& help, QString& helpText);

} // namespace waymark::robotd
