#include "secret_file.hpp"

#include <QFile>

namespace waymark::app {

std::optional<QString> readSecretFile(const QString& path, const QString& what, QString& error) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        error = what + ": " + path + ": " + f.errorString();
        return std::nullopt;
    }
    const QString s = QString::fromUtf8(f.readAll()).trimmed();
    if (s.isEmpty()) {
        error = what + ": " + path + ": the file is empty";
        return std::nullopt;
    }
    return s;
}

} // namespace waymark::app
