#include "markers/code_averaging.hpp"

#include "markers/code_pose.hpp"
#include "markers/code_pose_fit.hpp"
#include "markers/code_visibility.hpp"
#include "markers/head_geometry.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace waymark {

std::optional<double> cornerSpreadPx(const std::vector<CodeSample>& samples,
                                     double same_yaw_tolerance) {
    // Group by head yaw (first sample of a group is its representative), then the unbiased
    // variance: squared deviations over (n_group - 1) per corner coordinate pair.
    std::vector<std::vector<const CodeSample*>> groups;
    for (const auto& s : samples) {
        bool placed = false;
        for (auto& g : groups)
            if (std::abs(angleDiff(g.front()->head_yaw, s.head_yaw)) <= same_yaw_tolerance) {
                g.push_back(&s);
                placed = true;
                break;
            }
        if (!placed)
            groups.push_back({&s});
    }
    double sum_sq = 0.0;
    int dof = 0;
    for (const auto& g : groups) {
        if (g.size() < 2)
            continue;
        for (size_t c = 0; c < 4; ++c) {
            Eigen::Vector2d mean = Eigen::Vector2d::Zero();
            for (const auto* s : g)
                mean += s->corners[c];
            mean /= double(g.size());
            for (const auto* s : g)
                sum_sq += (s->corners[c] - mean).squaredNorm();
            dof += int(g.size()) - 1;
        }
    }
    if (dof == 0)
        return std::nullopt;
    return std::sqrt(sum_sq / dof);
}

AveragedCode averageCodeSamples(const std::string& label, const std::vector<CodeSample>& samples,
                                double size_m, double height_m, const CameraIntrinsics& camera,
                                double camera_height, const CodeAveragingParams& params) {
    AveragedCode out;
    std::vector<Pose2> poses;
    std::vector<CodeSample> used;
    for (const auto& s : samples) {
        const auto pose = estimateCodePose(s.corners, size_m, camera);
        if (!pose) {
            ++out.pose_failures;
            continue;
        }
        poses.push_back(planarCodeInBody(pose->camera_from_code, s.head_yaw, camera_height));
        used.push_back(s);
    }
    const auto reject = [&](const std::string& why) {
        out.rejection = why;
        return out;
    };
    if (int(poses.size()) < params.min_samples) {
        std::ostringstream m;
        m << "too few images: " << poses.size() << " usable, " << params.min_samples << " needed";
        return reject(m.str());
    }
    // Yaw: circular mean of the samples near the medoid yaw. A small code's pose has a mirror
    // solution (the face turned the other way about the line of sight) that noise makes win in
    // some images; left in, each such image pulls the mean by about twice the view angle.
    size_t medoid = 0;
    double best_sum = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < poses.size(); ++i) {
        double sum = 0.0;
        for (const auto& p : poses)
            sum += std::abs(angleDiff(p.theta, poses[i].theta));
        if (sum < best_sum) {
            best_sum = sum;
            medoid = i;
        }
    }
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    double sx = 0.0, sy = 0.0;
    for (const auto& p : poses) {
        mean += p.t;
        if (std::abs(angleDiff(p.theta, poses[medoid].theta)) > params.yaw_outlier_rad) {
            ++out.yaw_outliers;
            continue;
        }
        sx += std::cos(p.theta);
        sy += std::sin(p.theta);
    }
    mean /= double(poses.size());
    double face = std::atan2(sy, sx);
    Eigen::Vector2d centre = mean;
    if (params.fit_over_images) {
        // One pose for all images, from the mean's face and from its mirror twin: the twin
        // that reprojects every image's corners better is the face.
        const CodePoseFit a =
            fitCodeOverImages(used, Pose2(mean, face), height_m, size_m, camera, camera_height);
        const CodePoseFit b = fitCodeOverImages(used, Pose2(mean, mirroredFaceYaw(mean, face)),
                                                height_m, size_m, camera, camera_height);
        const CodePoseFit& best = b.rms_px < a.rms_px ? b : a;
        centre = best.pose.t;
        face = best.pose.theta;
    }
    if (params.proven_view_margin > 0) {
        CodeVisibility vis = visibilityForCodeSize(size_m);
        vis.range_m *= params.proven_view_margin;
        vis.max_angle *= params.proven_view_margin;
        const double d = centre.norm();
        const double view = std::abs(codeViewAngle(centre, face));
        std::ostringstream m;
        m.precision(3);
        if (d > vis.range_m) {
            m << "beyond the proven range: " << d << " m away, " << vis.range_m << " m at most";
            return reject(m.str());
        }
        if (view > vis.max_angle) {
            m << "seen too obliquely: " << view * 180 / kPi << " deg from its face, "
              << vis.max_angle * 180 / kPi << " deg at most";
            return reject(m.str());
        }
    }
    double sq = 0.0;
    for (const auto& p : poses)
        sq += (p.t - mean).squaredNorm();
    out.position_sd_m = std::sqrt(sq / double(poses.size()));

    const auto spread = cornerSpreadPx(used, params.same_yaw_tolerance);
    if (!spread)
        return reject("no two images at one head yaw: no confidence index");
    if (*spread > params.max_corner_sd_px) {
        std::ostringstream m;
        m << "corner spread " << *spread << " px over the limit " << params.max_corner_sd_px;
        return reject(m.str());
    }
    if (out.position_sd_m > params.max_position_sd_m) {
        std::ostringstream m;
        m << "position spread " << out.position_sd_m << " m over the limit "
          << params.max_position_sd_m;
        return reject(m.str());
    }
    MappedCode code;
    code.label = label;
    code.pose = Pose2(centre, face);
    code.height_m = height_m;
    code.size_m = size_m;
    code.corner_sd_px = *spread;
    code.samples = int(poses.size());
    out.code = code;
    return out;
}

} // namespace waymark
