#pragma once

#include "lights/robot_map.hpp"
#include "lights/user_map.hpp"
#include "route/route.hpp"
#include "sim/scenario.hpp"

#include <vector>

namespace waymark {

// Returns the user-map route an operator would click for a scenario route's `via` (DESIGN.md
// §3): a node anchors on the user light of the world light nearest the node, a point on the
// user light nearest it with the matching offset expressed in robot-map axes. Evaluation-side
// code: it reads `truth` and the true poses of the trajectory rows (`truthRows` may be empty:
// the records' orientations then stand in). Throws std::runtime_error
// when a needed light was never mapped.
Route routeFromVia(const ScenarioRoute& route, const World& world, const RobotMap& robot,
                   const UserMap& user, const std::vector<Pose2>& truthRows);

// Returns the world position of a via item.
Eigen::Vector2d viaPoint(const ViaItem& item, const World& world);

} // namespace waymark
