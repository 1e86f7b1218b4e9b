#pragma once

#include "lights/robot_map.hpp"
#include "lights/user_map.hpp"

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// The robot-map light records as a graph: a *chain* edge joins records the robot drove between
// directly (consecutive along the trajectory: their relative geometry is odometry, consistent),
// a *jump* edge joins two records of one physical light (crossing it means re-attaching the pose
// from one record to the other). Routes and the local view are searched on it.
class InstanceGraph {
  public:
    struct Edge {
        size_t to;
        bool jump;
        double length; // robot-map distance; jumps cost `jumpCost`
    };

    // Builds the graph; throws std::invalid_argument when the user map is not of this robot map.
    InstanceGraph(const RobotMap& robot, const UserMap& user, double jumpCost = 2.0);

    size_t size() const { return adjacency_.size(); }
    const std::vector<Edge>& edges(size_t instance) const { return adjacency_[instance]; }
    // Returns the index of robot-map record `id`, or npos.
    size_t indexOf(const std::string& id) const;
    // Returns the records of user light `userLight` (empty when unknown).
    std::vector<size_t> instancesOf(const std::string& userLight) const;
    // Returns the user light a record belongs to.
    const std::string& userLightOf(size_t instance) const { return userOf_[instance]; }
    // Returns the robot-map pose of a record.
    const Pose2& pose(size_t instance) const { return robot_.lights[instance].pose; }
    const std::string& id(size_t instance) const { return robot_.lights[instance].id; }

    // Returns the transform from robot-map coordinates around record `i` to the user map:
    // the correction loop closing applied to the row the record was seen from.
    Pose2 toUserMap(size_t instance) const;
    // Returns the exact phase between two records of one light: the rotation a jump from `from`
    // to `to` applies: their orientations' difference, its half turn chosen by the user map.
    double jumpRotation(size_t from, size_t to) const;
    // Returns the jump transform: a pose near `from` re-expressed near `to`.
    Pose2 jumpTransform(size_t from, size_t to) const;

    static constexpr size_t npos = static_cast<size_t>(-1);

  private:
    const RobotMap& robot_;
    const UserMap& user_;
    std::vector<std::vector<Edge>> adjacency_;
    std::vector<std::string> userOf_;
};

// Returns the record nearest `point` (robot-map coordinates); npos for an empty graph.
size_t nearestInstance(const InstanceGraph& graph, const Eigen::Vector2d& point);

// Returns a robot-map pose carried onto the user map by the correction of its nearest record
// (where the studio draws the robot, where a fleet manager is told it is); nothing for an empty
// graph.
std::optional<Pose2> robotPoseOnUserMap(const InstanceGraph& graph, const Pose2& pose);

} // namespace waymark
