// The theoretical path of a markers task through a building of rooms (eval/shortest_walk):
// through the door, not through the wall.
#include "eval/shortest_walk.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace waymark;

namespace {

// A 6 m x 6 m box split by a wall at x = 0 with a door from y = 1.0 to 1.8 (or none).
PlacementSite twoRooms(bool door) {
    PlacementSite site;
    const Eigen::Vector2d c[4] = {{-3, -3}, {3, -3}, {3, 3}, {-3, 3}};
    for (int i = 0; i < 4; ++i)
        site.walls.push_back({c[i], c[(i + 1) % 4]});
    if (door) {
        site.walls.push_back({{0, -3}, {0, 1.0}});
        site.walls.push_back({{0, 1.8}, {0, 3}});
    } else {
        site.walls.push_back({{0, -3}, {0, 3}});
    }
    site.places = reachablePlaces(site.walls, {{-2, 0}, {2, 0}});
    return site;
}

} // namespace

TEST(ShortestWalk, GoesThroughTheDoor) {
    const auto walk = shortestWalk(twoRooms(true), {-2, 0}, {2, 0});
    ASSERT_TRUE(walk);
    // Hugging the door post at (0, 1.0) with 0.25 m clearance: 2 x sqrt(2^2 + 1.25^2) = 4.72 m;
    // the grid's steps add a little. The straight line (4 m) runs through the wall.
    EXPECT_GT(*walk, 4.70);
    EXPECT_LT(*walk, 5.0);
}

TEST(ShortestWalk, InOneRoomItIsTheStraightLine) {
    EXPECT_DOUBLE_EQ(*shortestWalk(twoRooms(true), {-2, -1}, {-1, 1}), std::hypot(1.0, 2.0));
}

TEST(ShortestWalk, NothingWithoutADoor) {
    EXPECT_FALSE(shortestWalk(twoRooms(false), {-2, 0}, {2, 0}));
}
