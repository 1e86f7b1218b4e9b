#pragma once

#include "route/instance_graph.hpp"
#include "route/route.hpp"

#include <stdexcept>

namespace waymark {

// An impossible route: the message names the waypoint (1-based) and what is wrong.
class RouteError : public std::runtime_error {
  public:
    RouteError(int waypoint, const std::string& problem);
    int waypoint() const { return waypoint_; }

  private:
    int waypoint_;
};

struct ConversionParams {
    double jump_cost = 2.0;        // metres a jump is worth when choosing records
    double chain_tolerance = 0.15; // m: no passed light lies further than this from its segment
};

// Converts a user-map route into a robot mission (paper §4.2): each waypoint's record is the
// one given or the one reached most cheaply; between waypoints the shortest path over the
// instance graph gives straight segments in robot-map coordinates (the chain of passed lights,
// simplified to `chain_tolerance`), and a jump wherever the path passes from one record of a
// light to another. Each segment lists its landmark lights. Throws RouteError for an
// impossible route.
Mission convertRoute(const Route& route, const RobotMap& robot, const UserMap& user,
                     const ConversionParams& params = {});

} // namespace waymark
