#include "recent_files.hpp"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <QStringList>

namespace waymark::studio {

namespace {
constexpr int kMaxRecentFiles = 8;
const QString kKey = QStringLiteral("recentFiles");
} // namespace

RecentFiles::RecentFiles(QMenu* menu, std::function<void(const QString&)> open, QObject* parent)
    : QObject(parent), menu_(menu), open_(std::move(open)) {
    rebuild();
}

void RecentFiles::add(const QString& path) {
    QSettings settings;
    QStringList files = settings.value(kKey).toStringList();
    const QString abs = QFileInfo(path).absoluteFilePath();
    files.removeAll(abs);
    files.prepend(abs);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    settings.setValue(kKey, files);
    rebuild();
}

void RecentFiles::rebuild() {
    menu_->clear();
    const QStringList files = QSettings().value(kKey).toStringList();
    for (const QString& f : files)
        menu_->addAction(QFileInfo(f).fileName(), this, [this, f] { open_(f); })->setToolTip(f);
    menu_->setEnabled(!files.isEmpty());
}

} // namespace waymark::studio
