#include "route/route_conversion.hpp"

#include "eval/scenario_runner.hpp"
#include "route/open_cycle_map.hpp"
#include "sim/scenario.hpp"

#include <gtest/gtest.h>

#include <memory>

using namespace waymark;
using waymark::test_maps::OpenCycleMap;
using waymark::test_maps::openCycleMap;

namespace {

const RobotMapLight& record(const RobotMap& map, const std::string& id) {
    const RobotMapLight* l = map.findLight(id);
    if (!l)
        throw std::invalid_argument("no record " + id);
    return *l;
}

// p' = pos(to) + R(rotation) (p - pos(from)): the jump of docs/formats.md.
Eigen::Vector2d applyJump(const RobotMap& map, const JumpStep& j, const Eigen::Vector2d& p) {
    return record(map, j.to_light).pose.t +
           Eigen::Rotation2Dd(j.rotation) * (p - record(map, j.from_light).pose.t);
}

// Expects each segment to start where the previous one ended (the first one at `start` when
// given), moved by the jumps in between.
void expectSegmentsChain(const Mission& m, const RobotMap& map,
                         std::optional<Eigen::Vector2d> start = std::nullopt) {
    std::optional<Eigen::Vector2d> end = start;
    for (size_t i = 0; i < m.steps.size(); ++i) {
        if (const auto* j = std::get_if<JumpStep>(&m.steps[i])) {
            ASSERT_TRUE(end) << "step " << i << ": a jump before any segment";
            *end = applyJump(map, *j, *end);
            continue;
        }
        const auto& s = std::get<SegmentStep>(m.steps[i]);
        if (end) {
            EXPECT_LT((s.from - *end).norm(), 1e-9) << "step " << i;
        }
        EXPECT_GT((s.to - s.from).norm(), 1e-6) << "step " << i << " is empty";
        end = s.to;
    }
}

std::vector<JumpStep> jumpsOf(const Mission& m) {
    std::vector<JumpStep> out;
    for (const auto& s : m.steps)
        if (const auto* j = std::get_if<JumpStep>(&s))
            out.push_back(*j);
    return out;
}

const SegmentStep& firstSegment(const Mission& m) {
    for (const auto& s : m.steps)
        if (const auto* seg = std::get_if<SegmentStep>(&s))
            return *seg;
    throw std::logic_error("no segment");
}

const SegmentStep& lastSegment(const Mission& m) {
    for (auto it = m.steps.rbegin(); it != m.steps.rend(); ++it)
        if (const auto* seg = std::get_if<SegmentStep>(&*it))
            return *seg;
    throw std::logic_error("no segment");
}

// --- The Tsukuba sample (paper Fig. 3), run once per test binary ----------------------------

class TsukubaScenario : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (!outcome) {
            const Scenario s =
                loadScenario(WAYMARK_SOURCE_DIR "/resources/scenarios/tsukuba.scenario.json");
            outcome = std::make_unique<ScenarioOutcome>(runScenario(s));
        }
    }
    static const ConvertedRoute& route(const std::string& name) {
        for (const auto& r : outcome->routes)
            if (r.route.name == name)
                return r;
        throw std::invalid_argument("no route " + name);
    }
    static const RobotMap& robot() { return outcome->learning.map; }
    static std::unique_ptr<ScenarioOutcome> outcome;
};
std::unique_ptr<ScenarioOutcome> TsukubaScenario::outcome;

} // namespace

TEST_F(TsukubaScenario, EToDThroughCJumpsOnceBetweenTheTwoRecordsOfC) {
    // Fig. 3: E and D are not joined in the robot map; going E -> C -> D without A and B needs
    // the jump from the record of C seen coming from E to the one seen coming from D.
    const ConvertedRoute& r = route("E to D through C");
    const Mission& m = r.mission;
    EXPECT_EQ(m.map_id, robot().map_id);
    const auto jumps = jumpsOf(m);
    ASSERT_EQ(jumps.size(), 1u);
    const RobotMapLight& from = record(robot(), jumps[0].from_light);
    const RobotMapLight& to = record(robot(), jumps[0].to_light);
    EXPECT_NE(from.id, to.id);
    EXPECT_EQ(from.truth, "N:C");
    EXPECT_EQ(to.truth, "N:C");
    EXPECT_TRUE(std::isfinite(jumps[0].rotation));
    // Both records are one user light: the C of the route.
    const UserLight* c = outcome->user_map.lightOfInstance(from.id);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c, outcome->user_map.lightOfInstance(to.id));
    ASSERT_EQ(r.route.waypoints.size(), 3u);
    EXPECT_EQ(r.route.waypoints[1].light, c->id);

    expectSegmentsChain(m, robot());
    // The first segment starts at the record of E (node waypoints have no offset).
    const auto& first = firstSegment(m);
    const auto eRecords = synthetic::recordsOf(robot(), "N:E");
    ASSERT_FALSE(eRecords.empty());
    bool atE = false;
    for (const auto& id : eRecords)
        atE |= (first.from - record(robot(), id).pose.t).norm() < 1e-9;
    EXPECT_TRUE(atE) << "first segment starts at " << first.from.transpose();
    // ... and the last ends at a record of D.
    const auto& last = lastSegment(m);
    bool atD = false;
    for (const auto& id : synthetic::recordsOf(robot(), "N:D"))
        atD |= (last.to - record(robot(), id).pose.t).norm() < 1e-9;
    EXPECT_TRUE(atD) << "last segment ends at " << last.to.transpose();
    // Through C, not around the block: E-C 20 m + C-D 45 m (around A and B would be 105 m).
    EXPECT_NEAR(m.length(), 65.0, 3.0);
}

TEST_F(TsukubaScenario, ReportCountsTheConvertedRoutes) {
    const auto& routes = outcome->report["routes"];
    ASSERT_EQ(routes.size(), 2u);
    for (const auto& r : routes) {
        const Mission& m = route(r["name"].get<std::string>()).mission;
        const auto [segments, jumps] = m.counts();
        EXPECT_EQ(r["segments"], segments);
        EXPECT_EQ(r["jumps"], jumps);
        EXPECT_NEAR(r["length_m"].get<double>(), m.length(), 1e-9);
        expectSegmentsChain(m, robot());
    }
    EXPECT_EQ(routes[0]["jumps"], 1);
}

// --- Small synthetic maps -------------------------------------------------------------------

namespace {

class OpenCycle : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { map = std::make_unique<OpenCycleMap>(openCycleMap()); }
    static std::unique_ptr<OpenCycleMap> map;
    const RobotMap& robot() const { return map->robot(); }
    const UserMap& user() const { return map->user; }
    Waypoint at(const std::string& truth) const {
        return {map->light(truth).id, std::nullopt, {0, 0}};
    }

    std::string refusal(const Route& route, const UserMap* otherUser = nullptr) const {
        try {
            convertRoute(route, robot(), otherUser ? *otherUser : user());
        } catch (const RouteError& e) {
            return e.what();
        }
        return "(no RouteError)";
    }
};
std::unique_ptr<OpenCycleMap> OpenCycle::map;

} // namespace

TEST_F(OpenCycle, TheRobotMapIsOpenAndTheUserMapClosed) {
    const auto c = map->records("N:C");
    ASSERT_EQ(c.size(), 2u);
    EXPECT_GT((record(robot(), c[0]).pose.t - record(robot(), c[1]).pose.t).norm(), 2.0);
    EXPECT_EQ(user().lightOfInstance(c[0]), user().lightOfInstance(c[1]));
    ASSERT_EQ(user().cycles.size(), 2u);
    EXPECT_EQ(user().cycles[0].kind, CycleKind::Loop);
    EXPECT_EQ(user().cycles[1].kind, CycleKind::DeadEnd);
}

TEST_F(OpenCycle, RouteAlongTheLearnedPathHasNoJump) {
    // E -> C -> A -> B, as driven while learning.
    const Route route{"along", {at("N:E"), at("N:A"), at("N:B")}};
    const Mission m = convertRoute(route, robot(), user());
    EXPECT_EQ(m.name, "along");
    EXPECT_EQ(m.map_id, robot().map_id);
    EXPECT_TRUE(jumpsOf(m).empty());
    expectSegmentsChain(m, robot());
    const auto e = map->records("N:E"), b = map->records("N:B"), a = map->records("N:A");
    EXPECT_LT((firstSegment(m).from - record(robot(), e[0]).pose.t).norm(), 1e-9);
    EXPECT_LT((lastSegment(m).to - record(robot(), b[0]).pose.t).norm(), 1e-9);
    // Some segment ends at the middle waypoint, A.
    bool atA = false;
    for (const auto& step : m.steps)
        if (const auto* seg = std::get_if<SegmentStep>(&step))
            atA |= (seg->to - record(robot(), a[0]).pose.t).norm() < 1e-9;
    EXPECT_TRUE(atA);
    EXPECT_NEAR(m.length(), 55.0, 1.0);
}

TEST_F(OpenCycle, OffsetsAreAddedInRobotMapAxes) {
    Route route{"offsets", {at("N:E"), at("N:A")}};
    route.waypoints[0].offset = {1.5, -0.25};
    route.waypoints[1].offset = {-2.0, 0.5};
    const Mission m = convertRoute(route, robot(), user());
    const auto e = map->records("N:E"), a = map->records("N:A");
    EXPECT_LT((firstSegment(m).from - (record(robot(), e[0]).pose.t + Eigen::Vector2d(1.5, -0.25)))
                  .norm(),
              1e-9);
    EXPECT_LT(
        (lastSegment(m).to - (record(robot(), a[0]).pose.t + Eigen::Vector2d(-2.0, 0.5))).norm(),
        1e-9);
}

TEST_F(OpenCycle, RouteAcrossTheOpenCycleJumpsBetweenTheRecordsOfC) {
    const Route route{"E to D through C", {at("N:E"), at("N:C"), at("N:D")}};
    const Mission m = convertRoute(route, robot(), user());
    const auto jumps = jumpsOf(m);
    ASSERT_EQ(jumps.size(), 1u);
    const auto c = map->records("N:C");
    EXPECT_EQ(jumps[0].from_light, c[0]);
    EXPECT_EQ(jumps[0].to_light, c[1]);
    expectSegmentsChain(m, robot());
    // The robot stands at the record of C when it jumps: the jump lands on the other record.
    size_t j = 0;
    while (!std::holds_alternative<JumpStep>(m.steps[j]))
        ++j;
    ASSERT_GT(j, 0u);
    ASSERT_LT(j + 1, m.steps.size());
    const auto& before = std::get<SegmentStep>(m.steps[j - 1]);
    const auto& after = std::get<SegmentStep>(m.steps[j + 1]);
    EXPECT_LT((before.to - record(robot(), c[0]).pose.t).norm(), 1e-9);
    EXPECT_LT((applyJump(robot(), jumps[0], before.to) - record(robot(), c[1]).pose.t).norm(),
              1e-9);
    EXPECT_LT((after.from - record(robot(), c[1]).pose.t).norm(), 1e-9);
    // The rotation is the exact phase: the difference of the corrections loop closing applied
    // around each record (the lights' own orientations only say it modulo pi).
    const InstanceGraph g(robot(), user());
    EXPECT_NEAR(jumps[0].rotation, g.jumpRotation(g.indexOf(c[0]), g.indexOf(c[1])), 1e-12);
    // Modulo pi it is the difference of the two records' orientations.
    EXPECT_NEAR(halfTurnDiff(jumps[0].rotation,
                             record(robot(), c[1]).pose.theta - record(robot(), c[0]).pose.theta),
                0.0, 1e-6);
    EXPECT_NEAR(m.length(), 35.0, 1.5);
}

TEST_F(OpenCycle, GivenInstanceIsKept) {
    // Through the second record of C the route from C to A must jump back to the first.
    const auto c = map->records("N:C");
    Waypoint start = at("N:C");
    start.instance = c[1];
    const Mission m = convertRoute({"C2 to A", {start, at("N:A")}}, robot(), user());
    const auto jumps = jumpsOf(m);
    ASSERT_EQ(jumps.size(), 1u);
    EXPECT_EQ(jumps[0].from_light, c[1]);
    EXPECT_EQ(jumps[0].to_light, c[0]);
    // Standing on the record, the robot jumps at once.
    ASSERT_TRUE(std::holds_alternative<JumpStep>(m.steps[0]));
    expectSegmentsChain(m, robot(), record(robot(), c[1]).pose.t);
    EXPECT_LT((firstSegment(m).from - record(robot(), c[0]).pose.t).norm(), 1e-9);
}

TEST_F(OpenCycle, RefusalsNameTheWaypointAndTheProblem) {
    const Waypoint e = at("N:E"), a = at("N:A");
    EXPECT_EQ(refusal({"short", {e}}), "route \"short\" needs at least two waypoints, has 1");
    EXPECT_EQ(refusal({"empty", {}}), "route \"empty\" needs at least two waypoints, has 0");
    EXPECT_EQ(refusal({"r", {e, {"u999", std::nullopt, {0, 0}}}}),
              "waypoint 2: unknown user-map light \"u999\"");
    EXPECT_EQ(refusal({"r", {{e.light, "l999", {0, 0}}, a}}),
              "waypoint 1: unknown robot-map light \"l999\"");
    const std::string aRecord = map->records("N:A")[0];
    EXPECT_EQ(refusal({"r", {e, a, {e.light, aRecord, {0, 0}}}}),
              "waypoint 3: robot-map light \"" + aRecord + "\" is not an instance of \"" + e.light +
                  "\"");
    EXPECT_EQ(refusal({"still", {e, e}}),
              "route \"still\" does not move: all its waypoints coincide");
    try {
        convertRoute({"r", {e, {"u999", std::nullopt, {0, 0}}}}, robot(), user());
        FAIL();
    } catch (const RouteError& err) {
        EXPECT_EQ(err.waypoint(), 2);
    }
}

TEST_F(OpenCycle, RefusesAWaypointNoCorridorLeadsTo) {
    // A user light with no record: nothing in the instance graph joins it to the rest.
    UserMap disconnected = user();
    disconnected.lights.push_back({"lonely", Pose2(100, 100, 0), {}, std::nullopt});
    EXPECT_EQ(refusal({"r", {at("N:E"), {"lonely", std::nullopt, {0, 0}}}}, &disconnected),
              "waypoint 2: no mapped corridor joins light \"" + at("N:E").light +
                  "\" (waypoint 1) and light \"lonely\"");
}

// DISABLED: core bug. convertRoute hangs (and allocates without bound) when the first waypoint
// of a leg has no record: Boost's Dijkstra marks unreachable vertices with
// numeric_limits<double>::max(), not infinity, so the `!std::isfinite(best)` check in
// route_conversion.cpp passes and the predecessor walk loops on a vertex that is its own
// predecessor.
TEST_F(OpenCycle, RefusesAStartNoCorridorLeadsFrom) {
    UserMap disconnected = user();
    disconnected.lights.push_back({"lonely", Pose2(100, 100, 0), {}, std::nullopt});
    EXPECT_EQ(refusal({"r", {{"lonely", std::nullopt, {0, 0}}, at("N:E")}}, &disconnected),
              "waypoint 2: no mapped corridor joins light \"lonely\" (waypoint 1) and light \"" +
                  at("N:E").light + "\"");
}

TEST_F(OpenCycle, RefusesAUserMapOfAnotherRobotMap) {
    const OpenCycleMap other = openCycleMap(99);
    ASSERT_NE(other.robot().map_id, robot().map_id);
    const Route route{"r", {at("N:E"), at("N:A")}};
    EXPECT_EQ(refusal(route, &other.user), "the user map was made from another robot map (" +
                                               other.robot().map_id.substr(0, 12) +
                                               "\u2026, this one is " +
                                               robot().map_id.substr(0, 12) + "\u2026)");
    UserMap truncated = user();
    truncated.trajectory.pop_back();
    EXPECT_EQ(refusal(route, &truncated),
              "the user map's trajectory does not match the robot map's");
}

// Issue "lights at real-world odometry": at 1-2 % drift the user map's heading around a record is
// tenths of a radian off, and a jump that took its rotation from there put the robot on a
// skewed heading after every open cycle. The tube orientations of the two records fix the angle;
// the user map only chooses its half turn.
TEST_F(OpenCycle, JumpRotationIsTheRecordsPhaseEvenWhenTheUserMapIsSkewed) {
    const auto c = map->records("N:C");
    const InstanceGraph exact(robot(), user());
    const double phase = exact.jumpRotation(exact.indexOf(c[0]), exact.indexOf(c[1]));
    UserMap skewed = user();
    const size_t row = record(robot(), c[1]).index;
    for (double skew : {0.25, -0.4}) {
        skewed.trajectory[row].pose.theta = user().trajectory[row].pose.theta + skew;
        const InstanceGraph g(robot(), skewed);
        const double r = g.jumpRotation(g.indexOf(c[0]), g.indexOf(c[1]));
        EXPECT_NEAR(
            halfTurnDiff(r, record(robot(), c[1]).pose.theta - record(robot(), c[0]).pose.theta),
            0.0, 1e-12)
            << "skew " << skew;
        EXPECT_NEAR(angleDiff(r, phase), 0.0, 1e-12) << "skew " << skew;
    }
}
