#pragma once

#include "base/json_fields.hpp"
#include "sim/depth_camera.hpp"
#include "sim/world.hpp"

#include <string>
#include <vector>

namespace waymark {

// Where a robot is put down: at world node `start`, facing the corridor toward `toward`.
struct TopoStart {
    std::string name;
    std::string start, toward;
};

// A topological task: put down at `from`, drive to `distance` m from `to` toward `to_toward`.
struct TopoTask {
    std::string name;
    TopoStart from;
    std::string to, to_toward;
    double distance = 0.0;
};

// The topological scenario's fields (docs/formats.md): the depth camera, the exploration, the
// kidnapped starts to localise from and the tasks.
struct TopoSpec {
    DepthCameraSpec depth;
    TopoStart explore;
    double max_distance_m = 800.0;
    std::string policy = "random";
    bool fuse_lengths = true; // false: the paper's rule, corridor types alone
    std::vector<TopoStart> localize;
    std::vector<TopoTask> tasks;
};

// Parses `explore`, `localize`, `tasks` and `robot.depth` of scenario `root` against `world`.
// Throws InputError at the first bad field.
TopoSpec parseTopoSpec(const JsonCursor& root, const World& world);

} // namespace waymark
