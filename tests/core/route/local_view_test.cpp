#include "route/local_view.hpp"

#include "route/open_cycle_map.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <set>

using namespace waymark;
using waymark::test_maps::OpenCycleMap;
using waymark::test_maps::openCycleMap;

namespace {

class LocalViewTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        map = std::make_unique<OpenCycleMap>(openCycleMap());
        graph = std::make_unique<InstanceGraph>(map->robot(), map->user);
    }
    static void TearDownTestSuite() {
        graph.reset();
        map.reset();
    }
    static LocalView view(const Eigen::Vector2d& centre, const Eigen::Vector2d& half = {12, 8},
                          const std::optional<std::string>& anchor = std::nullopt) {
        return computeLocalView(*graph, map->robot(), map->user, centre, half, anchor);
    }
    static const LocalViewLight* shown(const LocalView& v, const std::string& userLight) {
        for (const auto& l : v.lights)
            if (l.user_light == userLight)
                return &l;
        return nullptr;
    }
    static std::unique_ptr<OpenCycleMap> map;
    static std::unique_ptr<InstanceGraph> graph;
};
std::unique_ptr<OpenCycleMap> LocalViewTest::map;
std::unique_ptr<InstanceGraph> LocalViewTest::graph;

} // namespace

TEST_F(LocalViewTest, AnchorIsTheUserLightNearestTheCentre) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> x(-25, 30), y(-30, 10);
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Vector2d centre(x(rng), y(rng));
        const UserLight* nearest = &map->user.lights.front();
        for (const auto& l : map->user.lights)
            if ((l.pose.t - centre).norm() < (nearest->pose.t - centre).norm())
                nearest = &l;
        const LocalView v = view(centre);
        EXPECT_EQ(v.anchor_light, nearest->id) << "centre " << centre.transpose();
        EXPECT_EQ(v.anchor_instance, nearest->instances.front());
        EXPECT_EQ(v.centre, centre);
        // The anchor is drawn exactly on its user light.
        const LocalViewLight* a = shown(v, nearest->id);
        ASSERT_NE(a, nullptr);
        EXPECT_EQ(a->instance_id, v.anchor_instance);
        EXPECT_LT((a->pose.t - nearest->pose.t).norm(), 1e-9);
        EXPECT_EQ(a->graph_distance, 0.0);
        // Each user light at most once.
        std::set<std::string> users;
        for (const auto& l : v.lights)
            EXPECT_TRUE(users.insert(l.user_light).second) << l.user_light;
    }
}

TEST_F(LocalViewTest, AnchorInstanceIsUsedOnlyWhenItIsARecordOfTheAnchor) {
    const UserLight& c = map->light("N:C");
    const auto records = map->records("N:C");
    ASSERT_EQ(records.size(), 2u);
    EXPECT_EQ(view(c.pose.t, {12, 8}, records[1]).anchor_instance, records[1]);
    EXPECT_EQ(view(c.pose.t, {12, 8}, records[0]).anchor_instance, records[0]);
    // A record of another light, or an unknown id, falls back to the first record.
    EXPECT_EQ(view(c.pose.t, {12, 8}, map->records("N:A")[0]).anchor_instance, records[0]);
    EXPECT_EQ(view(c.pose.t, {12, 8}, std::string("nope")).anchor_instance, records[0]);
}

TEST_F(LocalViewTest, ClickGivesTheNearestLightAndAnOffsetThatDrawsBackOnTheClick) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> cx(-20, 25), cy(-25, 5), unit(-1, 1);
    int clicks = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const Eigen::Vector2d centre(cx(rng), cy(rng)), half(12, 8);
        const LocalView v = view(centre, half);
        ASSERT_FALSE(v.lights.empty());
        for (int k = 0; k < 25; ++k) {
            const Eigen::Vector2d click =
                centre + Eigen::Vector2d(unit(rng) * half.x(), unit(rng) * half.y());
            const LocalViewLight* nearest = nullptr;
            for (const auto& l : v.lights)
                if (!nearest || (l.pose.t - click).norm() < (nearest->pose.t - click).norm())
                    nearest = &l;
            const auto w = waypointAtClick(v, click, 1e9);
            ASSERT_TRUE(w);
            EXPECT_EQ(w->light, nearest->user_light);
            ASSERT_TRUE(w->instance);
            EXPECT_EQ(*w->instance, nearest->instance_id);
            // The offset is in robot-map axes, from the record's robot-map position.
            const Eigen::Vector2d inRobot = nearest->robot_to_view.inverse() * click;
            EXPECT_LT((w->offset - (inRobot - graph->pose(nearest->instance).t)).norm(), 1e-9);
            const auto back = waypointInView(v, *graph, *w);
            ASSERT_TRUE(back);
            EXPECT_LT((*back - click).norm(), 1e-9) << "click " << click.transpose();
            ++clicks;
        }
    }
    EXPECT_EQ(clicks, 1000);
}

TEST_F(LocalViewTest, ClickFarFromEveryLightAddsNothing) {
    const UserLight& e = map->light("N:E");
    const LocalView v = view(e.pose.t);
    EXPECT_FALSE(waypointAtClick(v, e.pose.t + Eigen::Vector2d(0, 7), 3.0));
    EXPECT_TRUE(waypointAtClick(v, e.pose.t + Eigen::Vector2d(0, 2), 3.0));
    // A waypoint on a light not shown is not drawn.
    const LocalView small = view(e.pose.t, {3, 3});
    const UserLight& b = map->light("N:B");
    EXPECT_FALSE(waypointInView(small, *graph, {b.id, std::nullopt, {0, 0}}));
}

TEST_F(LocalViewTest, AcrossTheOpenCycleBothCorridorsAreShownJoined) {
    // Around C the view shows the corridor to D, which the robot map holds only near the second
    // record of C, re-attached through the jump so that it leaves C as in the building.
    const UserLight& c = map->light("N:C");
    const auto cRecords = map->records("N:C");
    const LocalView v = view(c.pose.t, {12, 12});
    ASSERT_EQ(v.anchor_instance, cRecords[0]);
    const LocalViewLight* anchor = shown(v, c.id);
    ASSERT_NE(anchor, nullptr);

    const UserLight& towardD = map->light("E:D-C:3"); // 5 m from C toward D
    const UserLight& towardA = map->light("E:C-A:1"); // 5 m from C toward A
    const LocalViewLight* d = shown(v, towardD.id);
    const LocalViewLight* a = shown(v, towardA.id);
    ASSERT_NE(d, nullptr);
    ASSERT_NE(a, nullptr);
    // Reached through the jump (at no cost), 5 m from C.
    EXPECT_NEAR(d->graph_distance, 5.0, 0.2);
    const RobotMapLight& dRecord = *map->robot().findLight(d->instance_id);
    const size_t c2Row = map->robot().findLight(cRecords[1])->index;
    EXPECT_TRUE(dRecord.index + 1 >= c2Row - 100 && dRecord.index <= c2Row + 100)
        << "the D corridor light should be the record next to the second C";
    // Without the jump the robot map puts that record far from the first C.
    const Eigen::Vector2d raw = dRecord.pose.t - map->robot().findLight(cRecords[0])->pose.t;
    ASSERT_GT(std::abs(raw.norm() - 5.0) + std::abs(raw.y() + 5.0), 2.0) << raw.transpose();
    // In the view both corridors leave C as in the user map: 5 m, in the user map's directions.
    for (const auto& [l, u] : {std::pair{d, &towardD}, std::pair{a, &towardA}}) {
        const Eigen::Vector2d drawn = l->pose.t - anchor->pose.t;
        const Eigen::Vector2d inUser = u->pose.t - c.pose.t;
        EXPECT_NEAR(drawn.norm(), 5.0, 0.2) << u->id;
        EXPECT_LT(std::abs(std::atan2(drawn.x() * inUser.y() - drawn.y() * inUser.x(),
                                      drawn.dot(inUser))),
                  0.05)
            << u->id << ": drawn " << drawn.transpose() << ", user map " << inUser.transpose();
    }
    // The trajectory of the second chart ends on the drawn C: a polyline joins C and the D light.
    bool joined = false;
    for (const auto& line : v.trajectory) {
        const bool cEnd = (line.front() - anchor->pose.t).norm() < 1e-6 ||
                          (line.back() - anchor->pose.t).norm() < 1e-6;
        const bool dEnd =
            (line.front() - d->pose.t).norm() < 1e-6 || (line.back() - d->pose.t).norm() < 1e-6;
        joined |= cEnd && dEnd;
    }
    EXPECT_TRUE(joined);
    // A waypoint given through the second record of C is drawn through the jump: with the offset
    // to the D light in that record's robot-map axes, it lands on the drawn D light.
    const Waypoint w{c.id, cRecords[1],
                     dRecord.pose.t - map->robot().findLight(cRecords[1])->pose.t};
    const auto drawn = waypointInView(v, *graph, w);
    ASSERT_TRUE(drawn);
    EXPECT_LT((*drawn - d->pose.t).norm(), 1e-6);
}

TEST_F(LocalViewTest, EmptyMapGivesAnEmptyView) {
    RobotMap robot;
    robot.trajectory.push_back({0, Pose2()});
    robot.map_id = computeMapId(robot);
    UserMap user;
    user.robot_map_id = robot.map_id;
    user.trajectory = robot.trajectory;
    const InstanceGraph g(robot, user);
    const LocalView v = computeLocalView(g, robot, user, {0, 0}, {5, 5});
    EXPECT_TRUE(v.lights.empty());
    EXPECT_TRUE(v.trajectory.empty());
    EXPECT_FALSE(waypointAtClick(v, {0, 0}));
}
