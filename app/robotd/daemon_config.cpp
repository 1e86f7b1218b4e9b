#include "daemon_config.hpp"

#include <QFile>
#include <QSet>

namespace waymark::robotd {

const QStringList& configKeys() {
    static const QStringList keys = {"listen",        "token_file", "backend",     "sim_scenario",
                                     "speed",         "state_dir",  "max_clients", "max_queue",
                                     "hello_timeout", "tls_cert",   "tls_key",     "insecure"};
    return keys;
}

std::optional<QList<ConfigEntry>> readDaemonConfig(const QString& path, QString& error) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        error = path + ": " + f.errorString();
        return std::nullopt;
    }
    QList<ConfigEntry> entries;
    QSet<QString> seen;
    const QList<QByteArray> lines = f.readAll().split('\n');
    for (int i = 0; i < lines.size(); ++i) {
        QString text = QString::fromUtf8(lines[i]);
        if (const qsizetype hash = text.indexOf('#'); hash >= 0)
            text.truncate(hash);
        text = text.trimmed();
        if (text.isEmpty())
            continue;
        const QString at = path + ":" + QString::number(i + 1) + ": ";
        const qsizetype eq = text.indexOf('=');
        if (eq <= 0) {
            error = at + "expected key = value, got \"" + text + "\"";
            return std::nullopt;
        }
        ConfigEntry e{text.left(eq).trimmed(), text.mid(eq + 1).trimmed(), i + 1};
        if (!configKeys().contains(e.key)) {
            error = at + "unknown key \"" + e.key + "\" (known: " + configKeys().join(", ") + ")";
            return std::nullopt;
        }
        if (seen.contains(e.key)) {
            error = at + "\"" + e.key + "\" is given twice";
            return std::nullopt;
        }
        seen.insert(e.key);
        entries.append(e);
    }
    return entries;
}

} // namespace waymark::robotd
