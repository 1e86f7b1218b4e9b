#include "markers/map_adjustment.hpp"

#include "geometry/angles.hpp"
#include "markers/code_visibility.hpp"

#include <Eigen/Dense>

#include <algorithm>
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
    // Dead-reckoned poses between two points of this map: (from, to, to's pose in from's frame).
    struct Walked {
        size_t from, to;
        Pose2 rel;
    };
    std::vector<Walked> walked;
    for (size_t i = 0; i < points.size(); ++i)
        if (points[i]->walked_pose)
            for (size_t k = 0; k < points.size(); ++k)
                if (points[k]->observation_point == points[i]->walked_from && k != i)
                    walked.push_back({k, i, *points[i]->walked_pose});
    if (codeIndex.empty() && walked.empty())
        return 0.0;

    const int np = int(points.size()) - 1, nc = int(codeIndex.size());
    const int n = 3 * (np + nc);
    std::vector<Pose2> pose(points.size());
    for (size_t i = 0; i < points.size(); ++i)
        pose[i] = map.observation_points.at(points[i]->observation_point);
    std::vector<Pose2> code(static_cast<size_t>(nc));
    for (const auto& [label, k] : codeIndex)
        code[size_t(k)] = map.codes.at(label).pose;

    // Each code's face starts where most of its measurements agree. Every measurement holds
    // the true face as one of its two solutions (as measured or mirrored); the mirrors differ
    // from point to point (by twice each view angle), so the face most of them share is the
    // true one. The nearest point's face, the tree's start, may be a mirror: the max-mixture
    // below would then keep the mirror and pull the other points' rotations toward it.
    const auto chooseFaces = [&] {
        std::vector<std::vector<double>> faces(static_cast<size_t>(nc));
        for (size_t i = 0; i < points.size(); ++i)
            for (const MappedCode& m : points[i]->codes)
                if (const auto ci = codeIndex.find(m.label); ci != codeIndex.end()) {
                    auto& f = faces[size_t(ci->second)];
                    f.push_back(wrapAngle(pose[i].theta + m.pose.theta));
                    f.push_back(wrapAngle(pose[i].theta + mirroredFaceYaw(m.pose.t, m.pose.theta)));
                }
        for (int k = 0; k < nc; ++k) {
            const auto& f = faces[size_t(k)]; // pairs: measured, mirrored
            int bestSupport = -1;
            double bestFace = code[size_t(k)].theta;
            for (const double candidate : f) {
                int support = 0;
                double sx = 0.0, sy = 0.0;
                for (size_t j = 0; j + 1 < f.size(); j += 2) {
                    const double a = std::abs(angleDiff(f[j], candidate));
                    const double b = std::abs(angleDiff(f[j + 1], candidate));
                    const double near = a <= b ? f[j] : f[j + 1];
                    if (std::min(a, b) <= p.face_agreement_rad) {
                        ++support;
                        sx += std::cos(near), sy += std::sin(near);
                    }
                }
                if (support > bestSupport) {
                    bestSupport = support;
                    bestFace = std::atan2(sy, sx);
                }
            }
            code[size_t(k)].theta = bestFace;
        }
    };

    // The face misfit takes whichever of the measured face and its mirror (code_visibility) is
    // nearer the code's current face: a mirrored measurement is then a good one of the other
    // solution, not a 2x-view-angle pull (max-mixture; both have the same Jacobian).
    auto misfit = [&](size_t i, const MappedCode& m, int k, Eigen::Vector3d& r) {
        const Pose2& at = pose[i];
        const Eigen::Vector2d pos = at.rotation() * m.pose.t + at.t;
        r.head<2>() = pos - code[size_t(k)].t;
        const double face = wrapAngle(at.theta + m.pose.theta - code[size_t(k)].theta);
        const double mirror =
            wrapAngle(at.theta + mirroredFaceYaw(m.pose.t, m.pose.theta) - code[size_t(k)].theta);
        r(2) = std::abs(mirror) < std::abs(face) ? mirror : face;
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
        // A face seen head-on from afar is the least certain (a planar pose's tilt shows only
        // in second order there): on the three supervised samples' 198 reads, head-on (within
        // 3 deg) 1.0 deg RMS nearer than 1.8 m, 3.5 deg at 1.8-2.4 m, 5.4 deg beyond; from
        // 8 deg on, 0.4-1.5 deg at any distance.
        const double view = std::abs(codeViewAngle(m.pose.t, m.pose.theta));
        const double sa = p.angle_sd_rad + p.frontal_angle_sd_rad *
                                               std::exp(-view / p.frontal_view_rad) *
                                               std::clamp(d - p.frontal_from_m, 0.0, 1.5);
        w(2, 2) = 1.0 / (sa * sa);
        return w;
    };

    // Jacobian of a misfit (at * q) - other over (at's x, y, theta) and (other's x, y, theta):
    // a code measured from a point, or a walked pose's end from its start.
    const auto jacobian = [](const Pose2& at, const Eigen::Vector2d& q) {
        Eigen::Matrix<double, 3, 6> J = Eigen::Matrix<double, 3, 6>::Zero();
        const double c = std::cos(at.theta), s = std::sin(at.theta);
        J.block<2, 2>(0, 0).setIdentity();
        J(0, 2) = -s * q.x() - c * q.y();
        J(1, 2) = c * q.x() - s * q.y();
        J(2, 2) = 1.0;
        J.block<3, 3>(0, 3) = -Eigen::Matrix3d::Identity();
        return J;
    };
    const auto pointColumn = [](size_t i) { return i == 0 ? -1 : 3 * (int(i) - 1); };

    // The faces are chosen twice: on the tree's rotations, where a point joined through one
    // code's face can be turned by 0.1 rad and so split a true face's support, then on the
    // adjusted ones, which every shared code's position holds.
    for (int round = 0; round < 2; ++round) {
        chooseFaces();
        for (int it = 0; it < p.max_iterations; ++it) {
            Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
            Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
            // Adds one measurement's normal equations at unknown columns (-1: held fixed, the
            // root).
            const auto accumulate = [&](const Eigen::Matrix<double, 3, 6>& J,
                                        const Eigen::Matrix3d& w, const Eigen::Vector3d& r,
                                        int colA, int colB) {
                const Eigen::Matrix<double, 6, 6> Hb = J.transpose() * w * J;
                const Eigen::Matrix<double, 6, 1> gb = J.transpose() * w * r;
                const int cols[2] = {colA, colB};
                for (int a = 0; a < 2; ++a) {
                    if (cols[a] < 0)
                        continue;
                    g.segment<3>(cols[a]) += gb.segment<3>(3 * a);
                    for (int b = 0; b < 2; ++b)
                        if (cols[b] >= 0)
                            H.block<3, 3>(cols[a], cols[b]) += Hb.block<3, 3>(3 * a, 3 * b);
                }
            };
            for (size_t i = 0; i < points.size(); ++i)
                for (const MappedCode& m : points[i]->codes) {
                    const auto ci = codeIndex.find(m.label);
                    if (ci == codeIndex.end())
                        continue;
                    Eigen::Vector3d r;
                    misfit(i, m, ci->second, r);
                    Eigen::Matrix3d w = weights(i, m);
                    // A face neither as measured nor mirrored (a misread: door-c-in read
                    // office-wing's A37 0.75 rad off) weighs less the farther it is (Cauchy,
                    // re-weighted every iteration): at its full weight it turns the point.
                    const double sa = 1.0 / std::sqrt(w(2, 2));
                    w(2, 2) /= 1.0 + std::pow(r(2) / (p.face_outlier_sd * sa), 2);
                    accumulate(jacobian(pose[i], m.pose.t), w, r, pointColumn(i),
                               3 * (np + ci->second));
                }
            for (const Walked& wk : walked) {
                // r = (from * rel) - to.
                const Pose2& a = pose[wk.from];
                const Pose2& b = pose[wk.to];
                Eigen::Vector3d r;
                r.head<2>() = a.rotation() * wk.rel.t + a.t - b.t;
                r(2) = wrapAngle(a.theta + wk.rel.theta - b.theta);
                const double sp = p.walked_sd_m + p.walked_sd_per_m * wk.rel.t.norm();
                // A walk whose estimate went wrong (a misread fix before it) weighs less the
                // farther it is from what the codes say (Cauchy, as a face that fits neither).
                const double z2 = r.head<2>().squaredNorm() / (sp * sp) +
                                  std::pow(r(2) / p.walked_heading_sd_rad, 2);
                const double robust = 1.0 / (1.0 + z2 / (p.face_outlier_sd * p.face_outlier_sd));
                const Eigen::Matrix3d w =
                    robust *
                    Eigen::Vector3d(1.0 / (sp * sp), 1.0 / (sp * sp),
                                    1.0 / (p.walked_heading_sd_rad * p.walked_heading_sd_rad))
                        .asDiagonal();
                accumulate(jacobian(a, wk.rel.t), w, r, pointColumn(wk.from), pointColumn(wk.to));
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
