#pragma once

#include "markers/marker_map.hpp"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace waymark {

// Automatic learning of a marker map (paper §III-B: "the robot moves around in the environment
// and regularly stops to create observation points"). The robot knows no floor plan, only what
// it has seen: the straight line from a point to a code it read there is free (it saw the code
// along it). So it walks up such lines: from point O toward code c, stopping `approach_m`
// short of c, where it sees c closely and whatever lies beyond; the new point links to the map
// through c. The way to O follows the passages walked so far. Where no such line leads on
// (codes near at hand, a corridor seen at a slant), it tries the place straight in front of a
// code, where the code reads best: that line is not known to be free, so the robot faces it and
// walks only when its sonars find nothing nearer than the place. Then it steps into the
// openings its sonars found around a point (a scan before each sweep): a door between two rooms
// shows as one free direction between near walls, and no code in the room beyond may be in
// sight from the point before it. Last, it steps 1 m from a point in one of eight directions,
// to a place where a mapped code should be readable (so the new point links to the map), again
// after the sonars' check: the way round a corner.

struct MarkerExploreParams {
    double approach_m = 1.2; // stop this far short of the code (pose estimates are best < 1.5 m)
    double min_gap_m = 0.7;  // a stop nearer any point than this adds nothing
    int max_points = 100;    // learning stops after this many observation points
    double max_unseen_line_m = 2.2; // a line checked by sonar is at most this long (NAO: 2.55)
    double step_m = 1.0;            // the steps round a corner
    double view_distance_m = 2.5;   // a code is readable within this distance ...
    double view_angle = 0.7853981633974483; // ... and this angle off its face (pi/4)
    int scan_directions = 16;   // the sonar scan before each sweep: this many headings, a full turn
    double open_range_m = 1.6;  // a direction the sonars find free this far is an opening ...
    double open_margin_m = 0.5; // ... stepped into this far short of the echo ...
    double open_step_m = 1.2;   // ... and at most this far
    // A new point its codes place farther than this from where the robot's own estimate walked
    // it (from the point it walked from) is a wrong join and discarded.
    double join_check_m = 0.6;
    double join_check_rad = 0.35;
    double open_bump_m = 0.2; // or a direction this much farther than a neighbour, both nearer
    // A room joined weakly (by a walk, or through one code) is walked back from in steps of at
    // most this much, with a sweep at each stop: the stops by the door read codes of both sides.
    double link_step_m = 0.5;
};

// The sonars' free range around an observation point: ranges[j] along the heading
// j * 2 pi / ranges.size() counter-clockwise from the point's own heading.
struct SonarScan {
    std::vector<double> ranges;
};
using SonarScans = std::map<std::string, SonarScan>; // by observation point

// Where to observe from next: walk to observation point `from_point`, then straight toward
// code `code` up to `spot` (in global map `global_map`'s frame).
struct MarkerExploreGoal {
    size_t global_map = 0; // index in MarkerMap::global_maps
    std::string from_point;
    std::string code;
    Eigen::Vector2d spot = Eigen::Vector2d::Zero();
    double path_m = 0.0; // the walk: passages from the robot's point to from_point, then to spot
    bool check_line = false; // the line from from_point is not known free: sonar first
    // Walked to after from_point; the line to spot starts here instead (a spot by a wall is
    // approached head on, where the sonars judge the way by the wall ahead, not beside it).
    std::optional<Eigen::Vector2d> approach;
};

// The (point, code) pairs already tried (reached or given up).
using ExploreTried = std::set<std::pair<std::string, std::string>>;

// Returns the nearest goal (shortest walk) for a robot at observation point `at`, in the global
// map holding `at`: for each code and each point O that saw it, the spot approach_m short of
// the code on the line from O, moved back toward O until O is the point nearest to it (so that
// the way there is O's free line), kept when it is at least min_gap_m from every point and the
// pair (O, label) is not in `tried`. When no such spot is left: the spots approach_m in front of
// codes (pair (O, label + "/front"), O the point nearest the spot, at most max_unseen_line_m
// from it), with check_line. When none is left: for each scanned point O and direction j with
// range r >= open_range_m (or r at least both neighbours' and open_bump_m more than one's:
// a door too far for the cone to pass), the spot min(r - open_margin_m, open_step_m) along it (pair
// (O, "open/<j>")), with check_line. When none is left either: the steps of step_m from each
// point in eight directions (pair (O, "step/<k>")) to a place within the view distance and
// angle of a mapped code, with check_line. Every spot is at least min_gap_m from every point.
// Nothing when no goal remains (the map is explored) or `at` is unknown.
std::optional<MarkerExploreGoal> nextExploreGoal(const MarkerMap& map, const std::string& at,
                                                 const ExploreTried& tried,
                                                 const MarkerExploreParams& params = {},
                                                 const SonarScans& scans = {});

} // namespace waymark
