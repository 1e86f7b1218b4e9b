#include "markers/map_adjustment.hpp"

#include "geometry/angles.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <map>
#include <string>

namespace waymark {

double adjustGlobalMap(GlobalMap& map, const std::vector<LocalMap>& locals,
                       const MapAdjustmentParams& p) {
    // The points of this map, in the order of `locals`; the first is the fixed root.
    std::vector<const LocalMap*> points;
    for (const LocalMap& m : locals)
        if (map.observation_points.count(m.observation_point))
            points.push_back(&m);
    if (points.size() < 2)
        return 0.0;
    std::map<std::string, int> seen;
    for (const LocalMap* m : points)
        for (const MappedCode& c : m->codes)
            ++seen[c.label];
    std::map<std::string, int> codeIndex; // codes with unknowns: seen from two points or more
    for (const auto& [label, n] : seen)
        if (n >= 2 && map.codes.count(label))
            codeIndex.emplace(label, int(codeIndex.size()));
    if (codeIndex.empty())
        return 0.0;

    const int np = int(points.size()) - 1, nc = int(codeIndex.size());
    const int n = 3 * (np + nc);
    std::vector<Pose2> pose(points.size());
    for (size_t i = 0; i < points.size(); ++i)
        pose[i] = map.observation_points.at(points[i]->observation_point);
    std::vector<Pose2> code(static_cast<size_t>(nc));
    for (const auto& [label, k] : codeIndex)
        code[size_t(k)] = map.codes.at(label).pose;

    auto misfit = [&](size_t i, const MappedCode& m, int k, Eigen::Vector3d& r) {
        const Pose2& at = pose[i];
        const Eigen::Vector2d pos = at.rotation() * m.pose.t + at.t;
        r.head<2>() = pos - code[size_t(k)].t;
        r(2) = wrapAngle(at.theta + m.pose.theta - code[size_t(k)].theta);
    };
    // The information of one measurement in the map frame: along and across its line of sight
    // from point i, then the face direction.
    auto weights = [&](size_t i, const MappedCode& m) {
        const double d = m.pose.t.norm();
        const double sr = p.position_sd_m + p.range_sd_per_m * d;
        const double sl = p.position_sd_m + p.lateral_sd_per_m * d;
        const Eigen::Vector2d u =
            d > 0 ? Eigen::Vector2d(pose[i].rotation() * m.pose.t / d) : Eigen::Vector2d(1, 0);
        const Eigen::Vector2d v(-u.y(), u.x());
        Eigen::Matrix3d w = Eigen::Matrix3d::Zero();
        w.topLeftCorner<2, 2>() = u * u.transpose() / (sr * sr) + v * v.transpose() / (sl * sl);
        w(2, 2) = 1.0 / (p.angle_sd_rad * p.angle_sd_rad);
        return w;
    };

    for (int it = 0; it < p.max_iterations; ++it) {
        Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
        Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
        for (size_t i = 0; i < points.size(); ++i)
            for (const MappedCode& m : points[i]->codes) {
                const auto ci = codeIndex.find(m.label);
                if (ci == codeIndex.end())
                    continue;
                Eigen::Vector3d r;
                misfit(i, m, ci->second, r);
                const Eigen::Matrix3d w = weights(i, m);
                // Jacobian of r over (point i's x, y, theta) and (the code's x, y, theta).
                Eigen::Matrix<double, 3, 6> J = Eigen::Matrix<double, 3, 6>::Zero();
                const double c = std::cos(pose[i].theta), s = std::sin(pose[i].theta);
                const Eigen::Vector2d& q = m.pose.t;
                J.block<2, 2>(0, 0).setIdentity();
                J(0, 2) = -s * q.x() - c * q.y();
                J(1, 2) = c * q.x() - s * q.y();
                J(2, 2) = 1.0;
                J.block<3, 3>(0, 3) = -Eigen::Matrix3d::Identity();
                const Eigen::Matrix<double, 6, 6> Hb = J.transpose() * w * J;
                const Eigen::Matrix<double, 6, 1> gb = J.transpose() * w * r;
                const int cols[2] = {i == 0 ? -1 : 3 * (int(i) - 1), 3 * (np + ci->second)};
                for (int a = 0; a < 2; ++a) {
                    if (cols[a] < 0)
                        continue; // the root is held fixed
                    g.segment<3>(cols[a]) += gb.segment<3>(3 * a);
                    for (int b = 0; b < 2; ++b)
                        if (cols[b] >= 0)
                            H.block<3, 3>(cols[a], cols[b]) += Hb.block<3, 3>(3 * a, 3 * b);
                }
            }
        const Eigen::VectorXd step = H.ldlt().solve(-g);
        if (!step.allFinite())
            break;
        for (int i = 1; i <= np; ++i) {
            pose[size_t(i)].t += step.segment<2>(3 * (i - 1));
            pose[size_t(i)].theta = wrapAngle(pose[size_t(i)].theta + step(3 * (i - 1) + 2));
        }
        for (int k = 0; k < nc; ++k) {
            code[size_t(k)].t += step.segment<2>(3 * (np + k));
            code[size_t(k)].theta = wrapAngle(code[size_t(k)].theta + step(3 * (np + k) + 2));
        }
        if (step.squaredNorm() < p.tolerance)
            break;
    }

    // Write back: the points, the adjusted codes, and the codes seen once from their point.
    double sum = 0.0;
    int count = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        map.observation_points[points[i]->observation_point] = pose[i];
        for (const MappedCode& m : points[i]->codes) {
            const auto ci = codeIndex.find(m.label);
            if (ci == codeIndex.end()) {
                if (seen[m.label] == 1 && map.codes.count(m.label))
                    map.codes[m.label].pose = pose[i] * m.pose;
                continue;
            }
            Eigen::Vector3d r;
            misfit(i, m, ci->second, r);
            sum += r.head<2>().squaredNorm();
            ++count;
        }
    }
    for (const auto& [label, k] : codeIndex)
        map.codes[label].pose = code[size_t(k)];
    return count ? std::sqrt(sum / count) : 0.0;
}

} // namespace waymark
