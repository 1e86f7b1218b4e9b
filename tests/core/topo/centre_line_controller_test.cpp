// The centre-line controller (Remark 1): sign tests.
#include "topo/centre_line_controller.hpp"

#include <gtest/gtest.h>

using namespace waymark;

TEST(CentreLineController, UnknownPoseGoesStraightAtSpeed) {
    const CentreLineParams p;
    const auto [v, w] = centreLineCommand(CorridorObservation{}, p);
    EXPECT_DOUBLE_EQ(v, p.speed);
    EXPECT_DOUBLE_EQ(w, 0.0);
}

TEST(CentreLineController, SteersTowardsTheCentreLine) {
    CorridorObservation o;
    o.lateral_offset = 0.3; // left of the centre: turn right
    o.heading_error = 0.0;
    EXPECT_LT(centreLineCommand(o).second, 0.0);
    o.lateral_offset = -0.3;
    EXPECT_GT(centreLineCommand(o).second, 0.0);
    o.lateral_offset = 0.0;
    o.heading_error = 0.1; // turned left: turn right
    EXPECT_LT(centreLineCommand(o).second, 0.0);
    o.heading_error = -0.1;
    EXPECT_GT(centreLineCommand(o).second, 0.0);
    // Already heading back towards the centre fast enough: no further turn that way.
    o.lateral_offset = 0.2;
    o.heading_error = -0.3;
    EXPECT_GE(centreLineCommand(o).second, 0.0);
}

TEST(CentreLineController, TurnRateIsClamped) {
    CentreLineParams p;
    CorridorObservation o;
    o.lateral_offset = 10.0;
    EXPECT_DOUBLE_EQ(centreLineCommand(o, p).second, -p.max_turn_rate);
}

TEST(CentreLineController, SlowsDownBeforeTheFrontWall) {
    const CentreLineParams p;
    CorridorObservation o;
    o.front_distance = 5.0;
    EXPECT_DOUBLE_EQ(centreLineCommand(o, p).first, p.speed);
    o.front_distance = 1.0;
    const double v = centreLineCommand(o, p).first;
    EXPECT_GT(v, 0.0);
    EXPECT_LT(v, p.speed);
    o.front_distance = 0.3;
    EXPECT_DOUBLE_EQ(centreLineCommand(o, p).first, 0.0);
}
