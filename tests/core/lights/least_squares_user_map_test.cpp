#include "lights/least_squares_user_map.hpp"
#include "lights/loop_closing.hpp"
#include "lights/synthetic_maps.hpp"
#include "lights/user_map_builder.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <complex>
#include <random>

using namespace waymark;
namespace syn = waymark::synthetic;

namespace {

// Returns the rms distance of the user lights to the true lights they stand for, after the best
// similarity transform (complex least squares: z' = a z + b).
double rmsAfterSimilarity(const UserMap& user, const syn::Drive& d) {
    std::vector<std::complex<double>> from, to;
    for (const auto& l : user.lights) {
        const RobotMapLight* first = d.map.findLight(l.instances.front());
        for (const auto& t : d.lights)
            if (first && first->truth && t.id == *first->truth) {
                from.emplace_back(l.pose.x(), l.pose.y());
                to.emplace_back(t.pose.x(), t.pose.y());
            }
    }
    std::complex<double> mf, mt;
    for (size_t i = 0; i < from.size(); ++i)
        mf += from[i], mt += to[i];
    mf /= double(from.size()), mt /= double(from.size());
    std::complex<double> num;
    double den = 0;
    for (size_t i = 0; i < from.size(); ++i)
        num += std::conj(from[i] - mf) * (to[i] - mt), den += std::norm(from[i] - mf);
    const std::complex<double> a = num / den;
    double sum = 0;
    for (size_t i = 0; i < from.size(); ++i)
        sum += std::norm(a * (from[i] - mf) + mt - to[i]);
    return std::sqrt(sum / from.size());
}

// Expects every record of each user light to sit on one pose after correction.
void expectRecordsCoincide(const RobotMap& robot, const UserMap& user, double metres,
                           const std::string& what) {
    for (const auto& l : user.lights)
        for (const auto& id : l.instances) {
            const Pose2 p = syn::correctedPose(robot, user, syn::indexOfRecord(robot, id));
            EXPECT_LT((p.t - l.pose.t).norm(), metres) << what << ": " << l.id << " / " << id;
            EXPECT_LT(std::abs(halfTurnDiff(p.theta, l.pose.theta)), 0.05)
                << what << ": " << l.id << " / " << id;
        }
}

syn::Corridors square() {
    syn::Corridors c;
    c.node("A", 0, 0), c.node("B", 20, 0), c.node("C", 20, 20), c.node("D", 0, 20);
    c.edge("A", "B"), c.edge("B", "C"), c.edge("C", "D"), c.edge("D", "A");
    return c;
}

} // namespace

TEST(LeastSquaresUserMap, ConstantDriftLoopComesBackLikeEq1) {
    // A constant heading drift per metre is what eq. 1 models exactly; least squares with
    // heading variance growing with distance spreads the same closure error the same way, so
    // both give back the true square (up to the rigid pose of row 0).
    syn::DriveParams params;
    params.bias = 0.01;
    params.crossings = {"A"};
    const syn::Drive d = syn::drive(square(), {"A", "B", "C", "D", "A"}, params);
    const UserMap paper = closeLoops(d.map, cyclesFromCrossings(d.map));
    const UserMap squares = leastSquaresUserMap(d.map, paper);
    EXPECT_EQ(squares.method, UserMapMethod::LeastSquares);
    ASSERT_EQ(squares.lights.size(), paper.lights.size());
    for (size_t i = 0; i < d.truth.size(); i += 7) {
        EXPECT_LT((paper.trajectory[i].pose.t - d.truth[i].t).norm(), 0.05) << "eq. 1-2, row " << i;
        EXPECT_LT((squares.trajectory[i].pose.t - d.truth[i].t).norm(), 0.05) << "row " << i;
    }
    EXPECT_LT(rmsAfterSimilarity(squares, d), 0.05);
}

TEST(LeastSquaresUserMap, OutAndBackLegsAreDrawnTogether) {
    // A 40 m dead end driven out and back with heading drift: eq. 1-2 closes the cycle at the
    // start, merges the legs' records in pairs but leaves the legs apart (a merged light sits
    // between its records); least squares makes each pair one point.
    syn::Corridors c;
    c.node("A", 0, 0), c.node("B", 40, 0);
    c.edge("A", "B");
    syn::DriveParams params;
    params.bias = 0.008;
    params.heading_noise = 0.02;
    params.seed = 3;
    params.crossings = {"A"};
    const syn::Drive d = syn::drive(c, {"A", "B", "A"}, params);
    const UserMap paper = closeLoops(d.map, cyclesFromCrossings(d.map));
    ASSERT_EQ(paper.cycles.size(), 1u);
    ASSERT_EQ(paper.cycles[0].kind, CycleKind::DeadEnd);
    const UserMap squares = leastSquaresUserMap(d.map, paper);
    // eq. 1-2 leaves records of one light apart, least squares does not.
    double paperGap = 0;
    for (const auto& l : paper.lights)
        for (const auto& id : l.instances)
            paperGap = std::max(
                paperGap,
                (syn::correctedPose(d.map, paper, syn::indexOfRecord(d.map, id)).t - l.pose.t)
                    .norm());
    ASSERT_GT(paperGap, 0.3);
    expectRecordsCoincide(d.map, squares, 0.1, "out and back");
    EXPECT_LT(rmsAfterSimilarity(squares, d), rmsAfterSimilarity(paper, d));
}

TEST(LeastSquaresUserMap, RandomWalkLoopsAreCloserToTheTruthThanEq1_2) {
    // Property over random drifts: the least-squares map closes every merged light and is, over
    // the trials, nearer the truth than eq. 1-2 (which puts a random walk's whole closure error
    // on a constant drift). Row 0 stays put.
    std::mt19937 rng(20261215);
    std::uniform_real_distribution<double> bias(-0.01, 0.01);
    double paperSum = 0, squaresSum = 0;
    for (int trial = 0; trial < 20; ++trial) {
        syn::DriveParams params;
        params.bias = bias(rng);
        params.heading_noise = 0.02;
        params.distance_noise = 0.002;
        params.seed = static_cast<unsigned>(trial + 1);
        params.crossings = {"A", "C"};
        const syn::Drive d = syn::drive(square(), {"A", "B", "C", "D", "A", "B", "C"}, params);
        const UserMap paper = closeLoops(d.map, cyclesFromCrossings(d.map));
        const UserMap squares = leastSquaresUserMap(d.map, paper);
        const std::string what = "trial " + std::to_string(trial);
        EXPECT_LT((squares.trajectory[0].pose.t - d.map.trajectory[0].pose.t).norm(), 1e-6);
        expectRecordsCoincide(d.map, squares, 0.15, what);
        paperSum += rmsAfterSimilarity(paper, d);
        squaresSum += rmsAfterSimilarity(squares, d);
    }
    EXPECT_LT(squaresSum, 0.9 * paperSum)
        << "eq. 1-2 " << paperSum / 20 << " m, least squares " << squaresSum / 20 << " m";
}

TEST(LeastSquaresUserMap, RefusesAUserMapOfAnotherRobotMap) {
    syn::DriveParams params;
    params.crossings = {"A"};
    const syn::Drive d = syn::drive(square(), {"A", "B", "C", "D", "A"}, params);
    UserMap paper = closeLoops(d.map, cyclesFromCrossings(d.map));
    UserMap fewer = paper;
    fewer.trajectory.pop_back();
    try {
        leastSquaresUserMap(d.map, fewer);
        FAIL() << "accepted a user map with fewer rows";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("trajectory rows"), std::string::npos) << e.what();
    }
    paper.lights[0].instances.push_back("l999");
    try {
        leastSquaresUserMap(d.map, paper);
        FAIL() << "accepted an unknown record";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("l999"), std::string::npos) << e.what();
    }
}

TEST(LeastSquaresUserMap, MethodIsWrittenReadAndChecked) {
    syn::DriveParams params;
    params.crossings = {"A"};
    const syn::Drive d = syn::drive(square(), {"A", "B", "C", "D", "A"}, params);
    const UserMap u = buildUserMap(d.map, cyclesFromCrossings(d.map));
    EXPECT_EQ(u.method, kDefaultUserMapMethod);
    nlohmann::ordered_json j = userMapToJson(u);
    EXPECT_EQ(j["method"], "least-squares");
    EXPECT_EQ(parseUserMap(j, "u.json").method, UserMapMethod::LeastSquares);
    j.erase("method"); // files before the field: the paper's method
    EXPECT_EQ(parseUserMap(j, "u.json").method, UserMapMethod::Paper);
    j["method"] = "magic";
    try {
        parseUserMap(j, "u.json");
        FAIL() << "accepted method \"magic\"";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("u.json"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("least-squares"), std::string::npos) << e.what();
    }
}
