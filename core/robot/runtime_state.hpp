#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace waymark {

class RobotRuntime;

// What a robot keeps across a restart or a crash: its current map and the missions stored on
// it, as one "waymark-robot-state" document (docs/formats.md). waymarkd writes it atomically
// under its state directory after each change and reads it back at start.

// Returns the runtime's kept state; without a current map, a document with no map.
nlohmann::ordered_json robotStateToJson(const RobotRuntime& runtime);

// Installs the state written by robotStateToJson into `runtime`: its map becomes current with
// the same id and its missions are stored under the same ids. Throws InputError naming `source`
// and the field when the document is malformed or a modality refuses its map or a mission; the
// map and missions read before the error may then be installed, so callers start afresh.
void restoreRobotState(RobotRuntime& runtime, const nlohmann::ordered_json& state,
                       const std::string& source);

} // namespace waymark
