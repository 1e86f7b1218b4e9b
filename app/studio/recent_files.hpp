#pragma once

#include <QObject>
#include <QString>

#include <functional>

class QMenu;

namespace waymark::studio {

// File → Open Recent: the last projects opened or saved, kept in QSettings ("recentFiles",
// absolute paths, newest first, at most eight) and listed in `menu`.
class RecentFiles : public QObject {
    Q_OBJECT
  public:
    // Lists the saved entries in `menu`; choosing one calls `open` with its path.
    RecentFiles(QMenu* menu, std::function<void(const QString&)> open, QObject* parent = nullptr);

    // Puts `path` first (once) and lists the menu again.
    void add(const QString& path);

  private:
    void rebuild();

    QMenu* menu_;
    std::function<void(const QString&)> open_;
};

} // namespace waymark::studio
