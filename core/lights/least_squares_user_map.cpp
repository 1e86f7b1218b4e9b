#include "lights/least_squares_user_map.hpp"

#include "geometry/light_pose_mean.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <cmath>
#include <map>
#include <stdexcept>

namespace waymark {
namespace {

// Accumulates the normal equations of residuals of the form x[b] - x[a] - target (weight w)
// and priors x[a] - target, over N unknowns and `columns` right-hand sides at once.
class DifferenceSystem {
  public:
    DifferenceSystem(size_t n, int columns) : n_(n), rhs_(Eigen::MatrixXd::Zero(n, columns)) {}

    void difference(size_t a, size_t b, const Eigen::RowVectorXd& target, double w) {
        add(a, a, w), add(b, b, w), add(a, b, -w), add(b, a, -w);
        rhs_.row(b) += w * target;
        rhs_.row(a) -= w * target;
    }
    void prior(size_t a, const Eigen::RowVectorXd& target, double w) {
        add(a, a, w);
        rhs_.row(a) += w * target;
    }
    // Returns the least-squares solution; throws when the system is singular.
    Eigen::MatrixXd solve() const {
        Eigen::SparseMatrix<double> m(static_cast<Eigen::Index>(n_), static_cast<Eigen::Index>(n_));
        m.setFromTriplets(triplets_.begin(), triplets_.end());
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(m);
        if (solver.info() != Eigen::Success)
            throw std::runtime_error("least-squares user map: singular system");
        return solver.solve(rhs_);
    }

  private:
    void add(size_t r, size_t c, double v) {
        triplets_.emplace_back(static_cast<int>(r), static_cast<int>(c), v);
    }
    size_t n_;
    std::vector<Eigen::Triplet<double>> triplets_;
    Eigen::MatrixXd rhs_;
};

Eigen::RowVectorXd scalar(double v) {
    return Eigen::RowVectorXd::Constant(1, v);
}

// Returns the headings of a trajectory made continuous (no jump of 2 pi between rows).
std::vector<double> unwrappedHeadings(const std::vector<TrajectoryPoint>& rows) {
    std::vector<double> u(rows.size());
    for (size_t i = 0; i < rows.size(); ++i)
        u[i] = i == 0 ? rows[0].pose.theta
                      : u[i - 1] + angleDiff(rows[i].pose.theta, rows[i - 1].pose.theta);
    return u;
}

} // namespace

UserMap leastSquaresUserMap(const RobotMap& robot, const UserMap& closed,
                            const LeastSquaresParams& params) {
    const size_t n = robot.trajectory.size();
    if (closed.trajectory.size() != n)
        throw std::invalid_argument("least-squares user map: the user map has " +
                                    std::to_string(closed.trajectory.size()) +
                                    " trajectory rows, the robot map " + std::to_string(n));
    if (n == 0)
        return closed;
    std::map<std::string, size_t> record;
    for (size_t i = 0; i < robot.lights.size(); ++i)
        record[robot.lights[i].id] = i;
    // Each user light as the records it holds, the first one its reference.
    std::vector<std::vector<size_t>> groups;
    for (const auto& light : closed.lights) {
        groups.emplace_back();
        for (const auto& id : light.instances) {
            const auto it = record.find(id);
            if (it == record.end())
                throw std::invalid_argument("least-squares user map: user light " + light.id +
                                            " holds " + id + ", not a record of the robot map");
            groups.back().push_back(it->second);
        }
    }
    std::vector<Pose2> rel(robot.lights.size()); // each record relative to its row
    for (size_t i = 0; i < robot.lights.size(); ++i)
        rel[i] = robot.trajectory[robot.lights[i].index].pose.inverse() * robot.lights[i].pose;

    const std::vector<double> u = unwrappedHeadings(robot.trajectory);
    const std::vector<double> v = unwrappedHeadings(closed.trajectory); // eq. 1-2's phases
    std::vector<double> step(n, 0.0); // odometry travel of step i -> i+1 (turning included)
    for (size_t i = 0; i + 1 < n; ++i)
        step[i] = (robot.trajectory[i + 1].pose.t - robot.trajectory[i].pose.t).norm() +
                  params.turn_equivalent_m * std::abs(u[i + 1] - u[i]);
    constexpr double kMinStep = 1e-3; // m: keeps a standing robot's rows tied together
    const double anchor = 1e6;        // row 0 stays where the robot map has it

    // 1. Headings: each step keeps its odometry turn, each merged record its tube orientation.
    DifferenceSystem headings(n, 1);
    const double hv = params.heading_per_sqrt_m * params.heading_per_sqrt_m;
    for (size_t i = 0; i + 1 < n; ++i)
        headings.difference(i, i + 1, scalar(u[i + 1] - u[i]),
                            1.0 / (hv * std::max(step[i], kMinStep)));
    headings.prior(0, scalar(u[0]), anchor);
    const double lw = 1.0 / (params.light_heading * params.light_heading);
    for (const auto& g : groups)
        for (size_t k = 1; k < g.size(); ++k) {
            const size_t ra = robot.lights[g[0]].index, rb = robot.lights[g[k]].index;
            // theta_b + alpha_b = theta_a + alpha_a modulo pi; the half turns eq. 1-2 found.
            const double base = rel[g[0]].theta - rel[g[k]].theta;
            const double turns = std::round((v[rb] - v[ra] - base) / kPi);
            headings.difference(ra, rb, scalar(base + turns * kPi), lw);
        }
    const Eigen::MatrixXd theta = headings.solve();

    // 2. Positions: each odometry step turned by its heading correction; records coincide.
    DifferenceSystem positions(n, 2);
    const double pv = params.position_per_sqrt_m * params.position_per_sqrt_m;
    for (size_t i = 0; i + 1 < n; ++i) {
        const double correction = 0.5 * ((theta(i, 0) - u[i]) + (theta(i + 1, 0) - u[i + 1]));
        const Eigen::Vector2d d = Eigen::Rotation2Dd(correction) *
                                  (robot.trajectory[i + 1].pose.t - robot.trajectory[i].pose.t);
        positions.difference(i, i + 1, d.transpose(), 1.0 / (pv * std::max(step[i], kMinStep)));
    }
    positions.prior(0, robot.trajectory[0].pose.t.transpose(), anchor);
    const double pw = 1.0 / (params.light_position * params.light_position);
    auto offsetOf = [&](size_t light) { // the record seen from its row, in map axes
        return Eigen::Vector2d(Eigen::Rotation2Dd(theta(robot.lights[light].index, 0)) *
                               rel[light].t);
    };
    for (const auto& g : groups)
        for (size_t k = 1; k < g.size(); ++k) {
            const size_t ra = robot.lights[g[0]].index, rb = robot.lights[g[k]].index;
            positions.difference(ra, rb, (offsetOf(g[0]) - offsetOf(g[k])).transpose(), pw);
        }
    const Eigen::MatrixXd xy = positions.solve();

    UserMap out = closed;
    for (size_t i = 0; i < n; ++i)
        out.trajectory[i].pose = Pose2(xy(i, 0), xy(i, 1), wrapAngle(theta(i, 0)));
    for (size_t l = 0; l < groups.size(); ++l) {
        std::vector<Pose2> poses;
        for (size_t r : groups[l])
            poses.push_back(out.trajectory[robot.lights[r].index].pose * rel[r]);
        out.lights[l].pose = meanLightPose(poses);
    }
    out.method = UserMapMethod::LeastSquares;
    return out;
}

} // namespace waymark
