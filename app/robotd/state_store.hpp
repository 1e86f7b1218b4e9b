#pragma once

#include <QString>

#include <cstdint>
#include <optional>

namespace waymark {
class RobotRuntime;
}

namespace waymark::robotd {

// The robot's state directory (--state-dir, state_dir): the current map and its missions in one
// file, robot-state.json (core/robot/runtime_state.hpp), replaced atomically after each change
// and read back at start, so neither a restart nor a crash loses a learned building.
class StateStore {
  public:
    // An empty `dir` keeps nothing: every call is then a no-op.
    explicit StateStore(QString dir = QString());

    bool enabled() const { return !dir_.isEmpty(); }
    QString filePath() const;
    // Creates the directory when missing; false with `error` set when it cannot be made.
    bool open(QString& error) const;
    // Restores `runtime` from the file and returns a line for the log. Throws InputError when
    // the file exists but cannot be used (the runtime may then hold part of it).
    QString restore(RobotRuntime& runtime);
    // Renames an unusable file to robot-state.json.bad, so it is kept for a person to read
    // and the next write does not replace it; returns the new name, empty when it cannot.
    QString setAside() const;
    // Writes the runtime's state when it changed since the last write or restore. Returns
    // an error message (the disk is full, the directory went away), empty when all is kept.
    QString keep(const RobotRuntime& runtime);

  private:
    QString dir_;
    std::optional<std::uint64_t> kept_; // the runtime revision the file holds
};

} // namespace waymark::robotd
