#pragma once

#include <QList>
#include <QString>

#include <optional>

namespace waymark::robotd {

// One "key = value" line of waymarkd's configuration file (docs/robot-service.md).
struct ConfigEntry {
    QString key, value;
    int line = 0;
};

// The keys the configuration file may hold, in the order docs/robot-service.md lists them.
const QStringList& configKeys();

// Reads a configuration file: "key = value" lines, '#' starts a comment, blank lines ignored.
// Returns the entries in file order, or nothing with `error` naming the file and line (a line
// without '=', an unknown key, a key given twice, an unreadable file).
std::optional<QList<ConfigEntry>> readDaemonConfig(const QString& path, QString& error);

} // namespace waymark::robotd
