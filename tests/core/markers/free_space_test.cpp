// The free floor of a marker map (markers/free_space.hpp) and the navigator's use of it: plans
// across open floor and through doors, never through a wall; the paper's §V move length.
#include "markers/free_space.hpp"
#include "markers/marker_navigation.hpp"
#include "synthetic_marker_world.hpp"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

// A code at (x, y) whose face looks toward `yaw`, in the map's frame.
const auto code = waymark::testing::mappedCode;

// Adds point `name` at `at` (facing +x) that saw `codes` (map frame) to both the local maps
// and the global map.
void see(MarkerMap& m, GlobalMap& g, const std::string& name, const Eigen::Vector2d& at,
         const std::vector<MappedCode>& codes) {
    LocalMap l;
    l.observation_point = name;
    const Pose2 pose(at, 0.0);
    for (MappedCode c : codes) {
        g.codes[c.label] = c;
        c.pose = pose.inverse() * c.pose;
        l.codes.push_back(c);
    }
    m.local_maps.push_back(l);
    g.observation_points[name] = pose;
}

const double kUp = kPi / 2, kDown = -kPi / 2;

// A room (y 0..3, x 0..4) under a hall (y 3..6), the wall between them at y = 3 with a door
// at x 1.6..2.4. R stands in the room, D in the door, H1 and H2 in the hall; H1 reads a room
// code through the door.
struct DoorBuilding {
    MarkerMap map;
    GlobalMap g;
    DoorBuilding() {
        const std::vector<MappedCode> roomSouth{code("R1", 1, 0, kUp), code("R2", 2, 0, kUp),
                                                code("R3", 3, 0, kUp)};
        const std::vector<MappedCode> hallNorth{code("N1", 1, 6, kDown), code("N2", 2, 6, kDown),
                                                code("N3", 3, 6, kDown), code("N4", 4, 6, kDown)};
        // The hall side of the wall between them, either side of the door.
        const std::vector<MappedCode> hallSouth{code("S1", 0.6, 3, kUp), code("S2", 1.2, 3, kUp),
                                                code("S3", 2.8, 3, kUp), code("S4", 3.6, 3, kUp)};
        see(map, g, "R", {2, 1.5}, roomSouth);
        std::vector<MappedCode> door = roomSouth;
        door.insert(door.end(), hallNorth.begin(), hallNorth.end());
        see(map, g, "D", {2, 3}, door);
        std::vector<MappedCode> hall = hallNorth;
        hall.insert(hall.end(), hallSouth.begin(), hallSouth.end());
        see(map, g, "H2", {3.5, 4.5}, hall);
        hall.push_back(roomSouth[1]); // R2, through the door
        see(map, g, "H1", {1.5, 4.5}, hall);
        g.links = {{"D", "R"}, {"D", "H1"}, {"D", "H2"}, {"H1", "H2"}};
    }
};

// Every x where the polyline start, way... is on the wall's line y = 3 (sampled every mm).
std::vector<double> wallCrossings(const Eigen::Vector2d& start,
                                  const std::vector<Eigen::Vector2d>& way) {
    std::vector<double> xs;
    Eigen::Vector2d a = start;
    for (const Eigen::Vector2d& b : way) {
        const int n = int((b - a).norm() / 0.001) + 1;
        for (int i = 0; i <= n; ++i) {
            const Eigen::Vector2d q = a + (b - a) * (double(i) / n);
            if (std::abs(q.y() - 3) <= 0.0005)
                xs.push_back(q.x());
        }
        a = b;
    }
    return xs;
}

} // namespace

TEST(FreeSpace, ARoomIsFreeUpToTheWallItsCodesAreOn) {
    DoorBuilding b;
    const FreeSpace f = freeSpaceOf(b.map, b.g);
    // Inside the triangle R, R1, R3: as far from the wall as from the triangle's sides.
    EXPECT_GT(clearanceAt(f, {2, 0.8}), 0.3);
    // Beyond the wall the codes are on: nothing is known.
    EXPECT_EQ(clearanceAt(f, {2, -0.3}), 0.0);
    EXPECT_TRUE(segmentIsFree(f, {2, 1.5}, {2, 0.5}, 0.25));
    EXPECT_FALSE(segmentIsFree(f, {2, 1.5}, {2, -0.5}, 0.25));
}

TEST(FreeSpace, CodesOnTwoWallsClearNothingBetweenThem) {
    MarkerMap m;
    GlobalMap g;
    // One code on a wall facing +y, one on a wall facing -x: a corner between them, which may
    // be a room's (open) or a jamb's (in the way). Only the robot's footprint is known free.
    see(m, g, "P", {0, 0}, {code("A", 0, -2, kUp), code("B", 2, 0, kPi)});
    const FreeSpace f = freeSpaceOf(m, g);
    EXPECT_EQ(clearanceAt(f, {0.8, -0.8}), 0.0);
    EXPECT_GT(clearanceAt(f, {0, 0}), 0.15);
}

TEST(FreeSpace, TwoPointsSeeEachOtherOnlyAcrossCodesOnBothSides) {
    // P and Q, 2 m apart, both read N (north of the line) and S (south): the floor between
    // them is free. With N alone, a wall could stand between them: not free.
    const auto build = [](bool south) {
        MarkerMap m;
        GlobalMap g;
        std::vector<MappedCode> seen{code("N", 1, 2, kDown)};
        if (south)
            seen.push_back(code("S", 1, -2, kUp));
        see(m, g, "P", {0, 0}, seen);
        see(m, g, "Q", {2, 0}, seen);
        return freeSpaceOf(m, g);
    };
    EXPECT_TRUE(segmentIsFree(build(true), {0, 0}, {2, 0}, 0.25));
    EXPECT_EQ(clearanceAt(build(false), {1, -0.1}), 0.0);
    EXPECT_FALSE(segmentIsFree(build(false), {0, 0}, {2, 0}, 0.25));
}

TEST(FreeSpace, TheWayFromRoomToHallGoesThroughTheDoor) {
    DoorBuilding b;
    const FreeSpace f = freeSpaceOf(b.map, b.g);
    const Eigen::Vector2d start(2.0, 0.8), goal(3.2, 5.2);
    // The straight line meets the wall at x = 2.6, beside the door.
    EXPECT_FALSE(segmentIsFree(f, start, goal, 0.25));
    // The images show a cone narrowing toward the door point (it saw through the door, not
    // its jambs): a slim robot (0.15 m) passes.
    EXPECT_FALSE(planThroughFreeSpace(f, b.g, start, goal, 0.25));
    const auto way = planThroughFreeSpace(f, b.g, start, goal, 0.15);
    ASSERT_TRUE(way);
    EXPECT_EQ(way->back(), goal);
    const std::vector<double> xs = wallCrossings(start, *way);
    ASSERT_FALSE(xs.empty());
    for (double x : xs) {
        EXPECT_GE(x, 1.6);
        EXPECT_LE(x, 2.4);
    }
    // A goal beyond what was seen is reached from the point nearest it, H2, as over the point
    // graph: the floor up to H2, then straight on.
    const auto beyond = planThroughFreeSpace(f, b.g, start, {8, 5}, 0.15);
    ASSERT_TRUE(beyond);
    ASSERT_GE(beyond->size(), 2u);
    EXPECT_EQ(beyond->back(), Eigen::Vector2d(8, 5));
    EXPECT_EQ((*beyond)[beyond->size() - 2], b.g.observation_points.at("H2").t);
    // Standing beyond H2 already, the robot walks on straight, not back to H2.
    const auto on = planThroughFreeSpace(f, b.g, {4.0, 4.6}, {8, 5}, 0.15);
    ASSERT_TRUE(on);
    EXPECT_EQ(*on, std::vector<Eigen::Vector2d>{Eigen::Vector2d(8, 5)});
}

TEST(FreeSpace, TheNavigatorCrossesOpenFloorStraight) {
    DoorBuilding b;
    const FreeSpace f = freeSpaceOf(b.map, b.g);
    MarkerNavParams p;
    const Pose2 robot(1.5, 5.0, 0.0);
    const Eigen::Vector2d goal(3.5, 5.2);
    // Over the free floor: straight at the goal.
    const MarkerNavAction a = nextMarkerAction(b.g, robot, goal, p, {&f, 0.0});
    ASSERT_EQ(a.kind, MarkerNavActionKind::Move);
    EXPECT_TRUE(a.plan->over_free_floor);
    EXPECT_EQ(a.plan->target, goal);
    EXPECT_FALSE(a.plan->target_point);
    // Without it: by the observation points (H1 is under 0.5 m away, then H2).
    const MarkerNavAction old = nextMarkerAction(b.g, robot, goal, p);
    ASSERT_EQ(old.kind, MarkerNavActionKind::Move);
    EXPECT_FALSE(old.plan->over_free_floor);
    ASSERT_TRUE(old.plan->target_point);
}

TEST(FreeSpace, MoveLengthIsTheRoomOverTheDrift) {
    FreeSpace f;
    f.clearance = cv::Mat(100, 100, CV_32F, cv::Scalar(0.45)); // 5 m square, 0.45 m everywhere
    MarkerNavParams p;
    p.adapt_move_length = true;
    p.move_length = 0.75, p.min_move_length = 0.2, p.body_radius_m = 0.15;
    const Eigen::Vector2d from(1, 1), to(4, 1);
    // Room beside the line 0.45 - 0.15 = 0.3 m: drift 0.8 per metre allows 0.375 m.
    EXPECT_NEAR(adaptedMoveLength(p, {&f, 0.8}, from, to), 0.375, 1e-6);
    EXPECT_DOUBLE_EQ(adaptedMoveLength(p, {&f, 0.2}, from, to), 0.75); // 1.5 m: capped
    EXPECT_DOUBLE_EQ(adaptedMoveLength(p, {&f, 5.0}, from, to), 0.2);  // never under the least
    EXPECT_DOUBLE_EQ(adaptedMoveLength(p, {nullptr, 0.8}, from, to), 0.75);
    p.adapt_move_length = false;
    EXPECT_DOUBLE_EQ(adaptedMoveLength(p, {&f, 0.8}, from, to), 0.75);
}

// P and Q, 2 m apart, read only N (north of the line): nothing joins them. A passage between
// them (the robot learning on its own walked from P to Q) is the swath its body swept, as wide
// as the footprint it stood on: the walk back is free with the navigator's 0.25 m.
TEST(FreeSpace, AWalkedPassageIsFree) {
    MarkerMap m;
    GlobalMap g;
    see(m, g, "P", {0, 0}, {code("N", 1, 2, kDown)});
    see(m, g, "Q", {2, 0}, {code("N", 1, 2, kDown)});
    EXPECT_FALSE(segmentIsFree(freeSpaceOf(m, g), {0, 0}, {2, 0}, 0.25));
    g.passages = {{"P", "Q"}};
    const FreeSpace f = freeSpaceOf(m, g);
    EXPECT_TRUE(segmentIsFree(f, {0, 0}, {2, 0}, 0.25));
    EXPECT_NEAR(clearanceAt(f, {1, 0}), 0.3, 0.05);
    EXPECT_EQ(clearanceAt(f, {1, 0.4}), 0.0);
}
