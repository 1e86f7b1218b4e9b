#include "state_store.hpp"

#include "base/json_file.hpp"
#include "robot/robot_runtime.hpp"
#include "robot/runtime_state.hpp"

#include <QDir>
#include <QFile>

#include <exception>

namespace waymark::robotd {

StateStore::StateStore(QString dir) : dir_(std::move(dir)) {}

QString StateStore::filePath() const {
    return QDir(dir_).filePath(QStringLiteral("robot-state.json"));
}

bool StateStore::open(QString& error) const {
    if (!enabled())
        return true;
    if (!QDir().mkpath(dir_)) {
        error = "state directory " + dir_ + ": cannot be created";
        return false;
    }
    return true;
}

QString StateStore::restore(RobotRuntime& runtime) {
    if (!enabled())
        return QString();
    const QString path = filePath();
    if (!QFile::exists(path)) {
        kept_ = runtime.keptRevision();
        return "state " + path + ": none yet, the robot starts without a map";
    }
    const auto state = readOrderedJsonFile(path.toStdString());
    restoreRobotState(runtime, state, path.toStdString());
    kept_ = runtime.keptRevision();
    return "state " + path + ": restored map " + QString::fromStdString(runtime.mapId()) + " (" +
           QString::fromStdString(runtime.currentModality()) + ") and " +
           QString::number(runtime.missionIds().size()) + " mission(s)";
}

QString StateStore::setAside() const {
    const QString bad = filePath() + ".bad";
    QFile::remove(bad);
    return QFile::rename(filePath(), bad) ? bad : QString();
}

QString StateStore::keep(const RobotRuntime& runtime) {
    if (!enabled() || kept_ == runtime.keptRevision())
        return QString();
    try {
        writeJsonFileAtomic(filePath().toStdString(), robotStateToJson(runtime));
    } catch (const std::exception& e) {
        return "state " + filePath() + ": not written: " + e.what();
    }
    kept_ = runtime.keptRevision();
    return QString();
}

} // namespace waymark::robotd
