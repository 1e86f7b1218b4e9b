// Automatic learning's choice of the next place (marker_explorer): along the free line that
// saw a code, else in front of a code, else a step round a corner, else into an opening the
// sonars found; each tried once. And the walked passages the plans follow.
#include "markers/marker_explorer.hpp"
#include "markers/marker_map_edit.hpp"
#include "markers/marker_map_io.hpp"
#include "markers/marker_path.hpp"
#include "synthetic_marker_world.hpp"

#include <algorithm>

#include <gtest/gtest.h>

namespace waymark {
namespace {

using testing::mappedCode;
const auto code = mappedCode;

// One point at the origin facing +x that sees a code 3 m ahead (its face toward the point)
// and one 1 m to its left.
MarkerMap onePoint() {
    MarkerMap map;
    LocalMap p1;
    p1.observation_point = "P1";
    p1.codes = {code("FAR", 3.0, 0.0, kPi), code("NEAR", 0.0, 1.0, -kPi / 2)};
    addLocalMap(map, p1);
    return map;
}

TEST(MarkerExplorer, WalksUpTheLineThatSawACode) {
    const MarkerMap map = onePoint();
    const auto goal = nextExploreGoal(map, "P1", {});
    ASSERT_TRUE(goal);
    EXPECT_EQ(goal->from_point, "P1");
    EXPECT_EQ(goal->code, "FAR");
    EXPECT_FALSE(goal->check_line); // the robot saw FAR along that line: it is free
    // 1.2 m short of the code, on the line from P1.
    EXPECT_NEAR(goal->spot.x(), 1.8, 1e-9);
    EXPECT_NEAR(goal->spot.y(), 0.0, 1e-9);
    EXPECT_NEAR(goal->path_m, 1.8, 1e-9);
}

TEST(MarkerExplorer, ThenInFrontOfACodeWithTheSonarsCheck) {
    const MarkerMap map = onePoint();
    ExploreTried tried{{"P1", "FAR"}};
    // NEAR is 1 m away (less than 1.2 + 0.7): no line to walk. In front of FAR: (1.8, 0), but
    // nearer than the min gap? No: 1.8 m from P1. In front of NEAR: (0, -0.2), 0.2 m from P1.
    const auto goal = nextExploreGoal(map, "P1", tried);
    ASSERT_TRUE(goal);
    EXPECT_EQ(goal->code, "FAR/front");
    EXPECT_TRUE(goal->check_line);
    EXPECT_NEAR(goal->spot.x(), 1.8, 1e-9);
    EXPECT_NEAR(goal->spot.y(), 0.0, 1e-9);
}

TEST(MarkerExplorer, ThenStepsWhereAMappedCodeIsReadable) {
    const MarkerMap map = onePoint();
    ExploreTried tried{{"P1", "FAR"}, {"P1", "FAR/front"}};
    const auto goal = nextExploreGoal(map, "P1", tried);
    ASSERT_TRUE(goal);
    EXPECT_TRUE(goal->check_line);
    EXPECT_EQ(goal->code.rfind("step/", 0), 0u) << goal->code;
    EXPECT_NEAR((goal->spot - Eigen::Vector2d::Zero()).norm(), 1.0, 1e-9);
    // Only where FAR or NEAR reads: within 2.5 m and 45 degrees of a face.
    const auto readable = [&](const Eigen::Vector2d& p) {
        for (const auto& c : {code("FAR", 3.0, 0.0, kPi), code("NEAR", 0.0, 1.0, -kPi / 2)}) {
            const Eigen::Vector2d to = p - c.pose.t;
            const Eigen::Vector2d n(std::cos(c.pose.theta), std::sin(c.pose.theta));
            if (to.norm() <= 2.5 && to.dot(n) >= to.norm() * std::cos(kPi / 4))
                return true;
        }
        return false;
    };
    EXPECT_TRUE(readable(goal->spot));
    // Every step tried: the map is explored.
    for (int k = 0; k < 8; ++k)
        tried.insert({"P1", "step/" + std::to_string(k)});
    EXPECT_FALSE(nextExploreGoal(map, "P1", tried));
    EXPECT_FALSE(nextExploreGoal(map, "nowhere", {}));
}

// Last, the openings of the point's sonar scan: a direction free beyond open_range_m (1.6),
// stepped into 1.2 m at most, or one farther than both its neighbours by 0.2 m (a door the
// +-20 degree cone cannot pass from afar), stepped into up to 0.5 m short of the echo; a spot
// nearer a point than 0.7 m is not worth a stop. Each tried once.
TEST(MarkerExplorer, LastIntoTheOpeningsTheSonarsFound) {
    const MarkerMap map = onePoint();
    ExploreTried tried{{"P1", "FAR"}, {"P1", "FAR/front"}};
    for (int k = 0; k < 8; ++k)
        tried.insert({"P1", "step/" + std::to_string(k)});
    SonarScans scans;
    scans["P1"].ranges.assign(16, 0.8);
    scans["P1"].ranges[12] = 2.55; // 270 degrees: free
    scans["P1"].ranges[2] = 1.3;   // 45 degrees: farther than its neighbours (0.8)
    scans["P1"].ranges[6] = 1.0;   // 135 degrees: farther too, but a stop 0.5 m from P1
    const MarkerExploreParams params;
    auto goal = nextExploreGoal(map, "P1", tried, params, scans);
    ASSERT_TRUE(goal);
    EXPECT_EQ(goal->code, "open/2"); // the nearer spot: 0.8 m
    EXPECT_TRUE(goal->check_line);
    EXPECT_NEAR(goal->spot.x(), 0.8 * std::cos(kPi / 4), 1e-9);
    EXPECT_NEAR(goal->spot.y(), 0.8 * std::sin(kPi / 4), 1e-9);
    tried.insert({"P1", "open/2"});
    goal = nextExploreGoal(map, "P1", tried, params, scans);
    ASSERT_TRUE(goal);
    EXPECT_EQ(goal->code, "open/12");
    EXPECT_NEAR(goal->spot.x(), 0.0, 1e-9);
    EXPECT_NEAR(goal->spot.y(), -1.2, 1e-9);
    EXPECT_NEAR(goal->path_m, 1.2, 1e-9);
    tried.insert({"P1", "open/12"});
    EXPECT_FALSE(nextExploreGoal(map, "P1", tried, params, scans));
    // The scan's headings turn with the point: P1 facing +y puts 270 degrees at +x.
    MarkerMap turned;
    LocalMap p1 = map.local_maps[0];
    addLocalMap(turned, p1);
    turned.global_maps[0].observation_points["P1"].theta = kPi / 2;
    tried.erase({"P1", "open/12"});
    goal = nextExploreGoal(turned, "P1", tried, params, scans);
    ASSERT_TRUE(goal);
    EXPECT_NEAR(goal->spot.x(), 1.2, 1e-9);
    EXPECT_NEAR(goal->spot.y(), 0.0, 1e-9);
}

TEST(MarkerExplorer, PlacesNearAPointAreNotWorthAStop) {
    MarkerMap map = onePoint();
    LocalMap p2;
    p2.observation_point = "P2";
    p2.walked_from = "P1";
    // P2 stands 1.8 m along x (where the first goal was), seeing FAR 1.2 m ahead.
    p2.codes = {code("FAR", 1.2, 0.0, kPi)};
    addLocalMap(map, p2);
    ASSERT_EQ(map.global_maps.size(), 1u);
    ASSERT_EQ(map.global_maps[0].passages.size(), 1u);
    // The line from P1 to FAR now ends at P2: its spot moves back toward P1 (0.1 m at a time)
    // until P1 is the nearest point, about halfway (0.9 m), never onto P2.
    const auto goal = nextExploreGoal(map, "P2", {});
    ASSERT_TRUE(goal);
    EXPECT_EQ(goal->from_point, "P1");
    EXPECT_NEAR(goal->spot.x(), 0.85, 0.051);
    EXPECT_NEAR(goal->path_m, 1.8 + goal->spot.x(), 1e-9); // back over the passage, then up
    // Tried, nothing remains along a line: the next is a code's front or a step.
    const auto next = nextExploreGoal(map, "P2", {{"P1", "FAR"}});
    ASSERT_TRUE(next);
    EXPECT_TRUE(next->check_line);
}

} // namespace
} // namespace waymark

namespace waymark {
namespace {

// Three points in a row, each seeing the next one's codes, and a fourth beside the first that
// shares a code with the third (seen through a doorway, say): the links join 1-3 directly, the
// walked passages only 1-2-3. Planning follows the passages; the file keeps them.
MarkerMap walkedRow() {
    MarkerMap map;
    const auto point = [&](const std::string& name, const std::string& from,
                           std::vector<MappedCode> codes) {
        LocalMap m;
        m.observation_point = name;
        m.walked_from = from;
        m.codes = std::move(codes);
        addLocalMap(map, m);
    };
    point("P1", "", {code("A", 1.0, 1.0, -kPi / 2), code("C", 3.0, -1.0, kPi / 2)});
    point("P2", "P1", {code("A", -1.0, 1.0, -kPi / 2), code("B", 1.0, 1.0, -kPi / 2)});
    point("P3", "P2", {code("B", -1.0, 1.0, -kPi / 2), code("C", -1.0, -1.0, kPi / 2)});
    return map;
}

TEST(MarkerPassages, PlansFollowWalkedPassagesNotLinks) {
    const MarkerMap map = walkedRow();
    ASSERT_EQ(map.global_maps.size(), 1u);
    const GlobalMap& g = map.global_maps[0];
    // P1 and P3 see C: a link, but nobody walked it.
    EXPECT_NE(
        std::find(g.links.begin(), g.links.end(), std::pair<std::string, std::string>{"P1", "P3"}),
        g.links.end());
    EXPECT_EQ(g.passages,
              (std::vector<std::pair<std::string, std::string>>{{"P1", "P2"}, {"P2", "P3"}}));
    EXPECT_EQ(shortestObservationPath(g, "P1", "P3"), (std::vector<std::string>{"P1", "P2", "P3"}));
    // Without passages (a supervised map), the link is the way.
    GlobalMap linksOnly = g;
    linksOnly.passages.clear();
    EXPECT_EQ(shortestObservationPath(linksOnly, "P1", "P3"),
              (std::vector<std::string>{"P1", "P3"}));
}

TEST(MarkerPassages, TheFileKeepsWalkedFromAndPassages) {
    const MarkerMap map = walkedRow();
    const auto j = markerMapToJson(map);
    EXPECT_EQ(j["local_maps"][1]["walked_from"], "P1");
    EXPECT_FALSE(j["local_maps"][0].contains("walked_from"));
    EXPECT_EQ(j["global_maps"][0]["passages"].size(), 2u);
    const MarkerMap back = parseMarkerMap(j, "m.json");
    EXPECT_EQ(back.local_maps[2].walked_from, "P2");
    EXPECT_EQ(back.global_maps[0].passages, map.global_maps[0].passages);
    auto bad = j;
    bad["local_maps"][1]["walked_from"] = "P9";
    try {
        parseMarkerMap(bad, "m.json");
        FAIL() << "accepted";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("/local_maps/1/walked_from: unknown observation "
                                             "point \"P9\""),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace waymark
