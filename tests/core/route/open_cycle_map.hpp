// A small map with an open cycle, in the manner of paper Fig. 3: a tail E - C, a block
// C A B D, the robot driven E C A B D C D with heading drift, crossings C and D labelled. The
// robot map has C twice, far apart; the user map closes the block (C1 - C2) and the dead end
// D - C - D (D1 - D2).
#pragma once

#include "lights/loop_closing.hpp"
#include "lights/synthetic_maps.hpp"

namespace waymark::test_maps {

struct OpenCycleMap {
    synthetic::Drive drive;
    UserMap user;

    const RobotMap& robot() const { return drive.map; }
    // The user light of physical light `truth` (e.g. "N:C").
    const UserLight& light(const std::string& truth) const {
        for (const auto& l : user.lights)
            if (l.truth == truth)
                return l;
        throw std::invalid_argument("no user light for " + truth);
    }
    // The records of physical light `truth`, in row order.
    std::vector<std::string> records(const std::string& truth) const {
        return synthetic::recordsOf(drive.map, truth);
    }
};

inline synthetic::Corridors openCycleCorridors() {
    synthetic::Corridors c;
    c.node("E", -15, 0), c.node("C", 0, 0), c.node("A", 20, 0), c.node("B", 20, -20),
        c.node("D", 0, -20);
    c.edge("E", "C"), c.edge("C", "A"), c.edge("A", "B"), c.edge("B", "D"), c.edge("D", "C");
    return c;
}

inline OpenCycleMap openCycleMap(unsigned seed = 4, double bias = 0.012) {
    synthetic::DriveParams params;
    params.bias = bias;
    params.heading_noise = 0.002;
    params.distance_noise = 0.002;
    params.seed = seed;
    params.crossings = {"C", "D"};
    OpenCycleMap m;
    m.drive = synthetic::drive(openCycleCorridors(), {"E", "C", "A", "B", "D", "C", "D"}, params);
    m.user = closeLoops(m.drive.map, cyclesFromCrossings(m.drive.map));
    return m;
}

} // namespace waymark::test_maps
