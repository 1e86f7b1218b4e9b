#pragma once

#include "markers/marker_map.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// Returns the observation point of `map` nearest to `position`, or nothing when it has none.
std::optional<std::string> closestObservationPoint(const GlobalMap& map,
                                                   const Eigen::Vector2d& position);

// Returns the shortest chain of observation points from `from` to `to` (both included) over
// the observation-point graph (an edge per map.passages pair, or per map.links pair when the
// map has no passage, weighted by the distance between the points; Dijkstra), or an empty
// vector when they are not connected or unknown.
std::vector<std::string> shortestObservationPath(const GlobalMap& map, const std::string& from,
                                                 const std::string& to);

// The paper's turnaround condition (§III-D) for a robot at `robot` about to head to waypoint
// `p_i`, followed by `p_next`: true (use p_next instead) when
// |angle(r, p_i - r)| + |angle(p_i - r, p_next - p_i)| > |angle(r, p_next - r)| + pi/2,
// angles being signed angles between direction vectors (r: the robot's heading).
bool causesTurnaround(const Pose2& robot, const Eigen::Vector2d& p_i,
                      const Eigen::Vector2d& p_next);

struct MarkerPlan {
    std::vector<std::string> path;                    // p_1 .. p_last (shortest path)
    Eigen::Vector2d target = Eigen::Vector2d::Zero(); // where to head now
    std::optional<std::string> target_point; // the observation point targeted; empty: destination
    bool turnaround_skip = false;            // the turnaround rule skipped the first waypoint
    bool over_free_floor = false;            // planned over the free floor (free_space.hpp)
};

// Plans from `robot` to `destination` (paper §III-D): p_1 nearest the robot (or, of the points
// at most `first_slack_m` farther, the one whose distance plus shortest path is least), p_last
// nearest the destination, the shortest path between them; the target is the first point of
// [p_1, ..., p_last, destination] not yet reached (within `reached_m`), replaced by the next
// one when it causes a turnaround (not over walked passages, where every waypoint is kept).
// Nothing when the map has no point or p_1, p_last are not
// connected.
std::optional<MarkerPlan> planMarkerPath(const GlobalMap& map, const Pose2& robot,
                                         const Eigen::Vector2d& destination, double reached_m,
                                         double first_slack_m = 0.0);

} // namespace waymark
