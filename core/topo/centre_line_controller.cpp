#include "topo/centre_line_controller.hpp"

#include <algorithm>

namespace waymark {

std::pair<double, double> centreLineCommand(const CorridorObservation& obs,
                                            const CentreLineParams& p) {
    double w = 0.0;
    if (obs.lateral_offset) // left of the centre line: turn right
        w -= p.k_offset * *obs.lateral_offset;
    if (obs.heading_error) // turned left of the axis: turn right
        w -= p.k_heading * *obs.heading_error;
    w = std::clamp(w, -p.max_turn_rate, p.max_turn_rate);

    double v = p.speed;
    if (obs.front_distance && p.slow_distance > p.stop_distance) {
        const double ramp =
            (*obs.front_distance - p.stop_distance) / (p.slow_distance - p.stop_distance);
        v *= std::clamp(ramp, 0.0, 1.0);
    }
    return {v, w};
}

} // namespace waymark
