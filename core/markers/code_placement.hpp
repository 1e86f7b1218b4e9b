#pragma once

#include "geometry/angles.hpp"
#include "markers/code_visibility.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace waymark {

// Where to stick codes so that a robot reads one from everywhere it can stand (paper Appendix
// A, Fig. 7): visibility of a code from a place, the places a robot reaches, and a greedy
// placement over candidate spots along the walls.

// One straight piece of wall (metres, building frame).
struct PlacementWall {
    Eigen::Vector2d a, b;
};

// A code on a wall: centre in the floor plane and the direction its printed face looks at.
struct PlacedCode {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double yaw = 0.0; // [-pi, pi)
};

// Returns true when the segment from `a` to `b` touches a wall.
bool crossesWall(const std::vector<PlacementWall>& walls, const Eigen::Vector2d& a,
                 const Eigen::Vector2d& b);

// Returns true when a robot at `place` reads `code`: within the range, the face turned toward
// the place within the angle, and no wall across the line of sight.
bool codeReadable(const std::vector<PlacementWall>& walls, const Eigen::Vector2d& place,
                  const PlacedCode& code, const CodeVisibility& vis);

// Returns the centres of the cells of a `step` grid that a round robot of radius `clearance`
// reaches from any of `seeds` without touching a wall (4-neighbour moves); empty when no seed
// is in free space.
std::vector<Eigen::Vector2d> reachablePlaces(const std::vector<PlacementWall>& walls,
                                             const std::vector<Eigen::Vector2d>& seeds,
                                             double step = 0.25, double clearance = 0.25);

// Returns, for each place, how many of `codes` it reads.
std::vector<int> coverageCounts(const std::vector<PlacementWall>& walls,
                                const std::vector<Eigen::Vector2d>& places,
                                const std::vector<PlacedCode>& codes, const CodeVisibility& vis);

// Returns the point of the walls nearest `p` and the face direction there that looks toward `p`
// (dragging a code in the studio keeps it on a wall); nothing without walls.
std::optional<PlacedCode> snapToWall(const std::vector<PlacementWall>& walls,
                                     const Eigen::Vector2d& p);

struct CodePlacementParams {
    CodeVisibility visibility;
    int k = 1;                     // codes every place should read
    std::optional<int> max_codes;  // stop after this many codes
    double wall_step_m = 0.25;     // candidate spots along each wall
    double corner_margin_m = 0.15; // no candidate nearer a wall's end (corners, door jambs)
};

struct CodePlacement {
    std::vector<PlacedCode> codes; // by x, then y (labels read left to right)
    std::vector<int> counts;       // codes read from each place
    int covered = 0;               // places reading at least k codes
    // Returns covered / places (1 for no place).
    double coverage() const {
        return counts.empty() ? 1.0 : double(covered) / double(counts.size());
    }
};

// Returns a placement: candidates every wall_step along both faces of every wall; repeatedly
// the candidate that brings the most places nearer k readable codes (ties: the one read from
// nearer, where its pose is more accurate) until every place reads k codes, no candidate helps,
// or max_codes; then codes whose removal keeps every place's min(count, k) are dropped.
CodePlacement planCodePlacement(const std::vector<PlacementWall>& walls,
                                const std::vector<Eigen::Vector2d>& places,
                                const CodePlacementParams& params = {});

} // namespace waymark
