#include "sim/autopilot.hpp"
#include "sim/corridor_graph.hpp"
#include "sim/diff_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace waymark;

namespace {
World deadEndWorld() {
    World w;
    w.nodes = {{"A", {0, 0}}, {"B", {10, 0}}, {"C", {10, 6}}};
    w.edges = {{"A", "B"}, {"B", "C"}};
    return w;
}

struct Drive {
    std::vector<std::string> arrivals;
    double maxLateral = 0;
    Pose2 end;
};

// Drives `walk` with a perfect robot, recording arrivals and the worst distance from the
// corridor centre line of the current leg.
Drive drive(const World& world, const std::vector<std::string>& walk) {
    RobotSpec spec;
    DiffDriveRobot robot(spec, walkStartPose(world, walk), 1);
    Autopilot pilot(world, walk);
    Drive d;
    for (int i = 0; i < 100000 && !pilot.done(); ++i) {
        if (auto a = pilot.takeArrival())
            d.arrivals.push_back(*a);
        const auto leg = pilot.leg();
        const Eigen::Vector2d a = world.nodes.at(walk[leg]), b = world.nodes.at(walk[leg + 1]);
        const Eigen::Vector2d dir = (b - a).normalized(), rel = robot.truePose().t - a;
        d.maxLateral = std::max(d.maxLateral, std::abs(dir.x() * rel.y() - dir.y() * rel.x()));
        const auto cmd = pilot.update(robot.truePose());
        robot.step(cmd.v, cmd.w, 0.05);
    }
    if (auto a = pilot.takeArrival())
        d.arrivals.push_back(*a);
    d.end = robot.truePose();
    return d;
}
} // namespace

TEST(Autopilot, TurnsRoundAtADeadEndAndComesBack) {
    const World w = deadEndWorld();
    const Drive d = drive(w, {"A", "B", "C", "B", "A"});
    EXPECT_EQ(d.arrivals, (std::vector<std::string>{"A", "B", "C", "B", "A"}));
    EXPECT_LT((d.end.t - w.nodes.at("A")).norm(), 0.02);
    EXPECT_NEAR(std::abs(d.end.theta), kPi, 0.03); // came back facing -x
    EXPECT_LT(d.maxLateral, 0.05);                 // stayed on the centre lines
}

TEST(CorridorGraph, ExpandsNonAdjacentStopsByShortestPath) {
    const World w = deadEndWorld();
    EXPECT_EQ(expandWalk(w, {"A", "C", "A"}), (std::vector<std::string>{"A", "B", "C", "B", "A"}));
    EXPECT_DOUBLE_EQ(edgeLength(w, "B", "C"), 6.0);
    EXPECT_LT(edgeLength(w, "A", "C"), 0.0);
    World broken = w;
    broken.nodes["Z"] = {50, 50};
    EXPECT_THROW(expandWalk(broken, {"A", "Z"}), std::invalid_argument);
}
