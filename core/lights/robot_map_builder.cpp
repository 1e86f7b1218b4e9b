#include "lights/robot_map_builder.hpp"

#include "lights/pixel_ratio.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace waymark {

RobotMapBuilder::RobotMapBuilder(CameraIntrinsics camera, RobotMapBuilderParams params)
    : camera_(camera), params_(std::move(params)) {}

size_t RobotMapBuilder::addOdometry(double t, const Pose2& odometry) {
    latest_ = {t, odometry};
    haveLatest_ = true;
    latestRecorded_ = false;
    // Thin the trajectory to rows a few centimetres apart: the map stays small and the
    // loop-closing equations see segments of sensible length.
    if (trajectory_.empty()) {
        trajectory_.push_back(latest_);
    } else {
        const auto& last = trajectory_.back().pose;
        if ((last.t - odometry.t).norm() >= params_.trajectory_spacing ||
            std::abs(angleDiff(last.theta, odometry.theta)) >= params_.trajectory_spacing)
            trajectory_.push_back(latest_);
    }
    latestRecorded_ = trajectory_.size() == 1 || trajectory_.back().t == t;
    return trajectory_.size() - 1;
}

DetectionOutcome RobotMapBuilder::addFrame(const cv::Mat& image) {
    if (!haveLatest_)
        throw std::logic_error("RobotMapBuilder: a frame before any odometry");
    const size_t frame = frames_++;
    const DetectionResult det = detectLight(image, camera_, params_.detector);
    if (trackOpen_ &&
        frame - tracks_.back().lastFrame > static_cast<size_t>(params_.max_gap_frames))
        trackOpen_ = false;
    if (!det.light)
        return det.outcome;

    // A light's row must be the exact pose it was seen from: record that sample.
    if (!latestRecorded_) {
        trajectory_.push_back(latest_);
        latestRecorded_ = true;
    }
    const size_t row = trajectory_.size() - 1;
    Observation obs{row, latest_.pose, *det.light};
    if (trackOpen_) {
        const auto& prev = tracks_.back().observations.back().light.centroid_px;
        if ((prev - obs.light.centroid_px).norm() > params_.max_jump_px)
            trackOpen_ = false;
    }
    if (!trackOpen_) {
        tracks_.emplace_back();
        trackOpen_ = true;
    }
    tracks_.back().observations.push_back(obs);
    tracks_.back().lastFrame = frame;
    return det.outcome;
}

std::vector<LiveLightRecord> RobotMapBuilder::takeLiveUpdates() {
    const Eigen::Vector2d centre(camera_.cx, camera_.cy);
    auto record = [&](size_t i) {
        const Track& track = tracks_[i];
        const Observation* best = &track.observations.front();
        for (const Observation& o : track.observations)
            if ((o.light.centroid_px - centre).norm() < (best->light.centroid_px - centre).norm())
                best = &o;
        return LiveLightRecord{"l" + std::to_string(liveIds_[i]), trajectory_[best->row].t,
                               best->odometry.t, track.crossing};
    };
    std::vector<LiveLightRecord> out;
    const size_t passed = trackOpen_ ? tracks_.size() - 1 : tracks_.size();
    for (; liveTracks_ < passed; ++liveTracks_) {
        // The same rule as finish(): a light seen in too few frames is no record.
        const bool kept =
            static_cast<int>(tracks_[liveTracks_].observations.size()) >= params_.min_observations;
        liveIds_.push_back(kept ? liveNext_++ : 0);
        if (kept)
            out.push_back(record(liveTracks_));
    }
    if (relabelled_ && *relabelled_ < liveTracks_ && liveIds_[*relabelled_] > 0)
        out.push_back(record(*relabelled_));
    relabelled_.reset();
    return out;
}

bool RobotMapBuilder::markCrossing(const std::string& label) {
    if (tracks_.empty())
        return false;
    tracks_.back().crossing = label;
    if (tracks_.size() - 1 < liveTracks_)
        relabelled_ = tracks_.size() - 1; // already announced: announce its label
    return true;
}

std::optional<double> calibrateMetresPerPixel(
    const std::vector<std::vector<std::pair<Eigen::Vector2d, Pose2>>>& viewsPerLight,
    const CameraIntrinsics& camera, double minParallaxPx) {
    std::vector<double> estimates;
    for (const auto& views : viewsPerLight) {
        if (views.size() < 2)
            continue;
        // The two views furthest apart in the image give the best-conditioned estimate.
        size_t bi = 0, bj = 0;
        double best = 0;
        for (size_t i = 0; i < views.size(); ++i)
            for (size_t j = i + 1; j < views.size(); j += std::max<size_t>(1, views.size() / 16)) {
                const double d = (views[i].first - views[j].first).norm();
                if (d > best)
                    best = d, bi = i, bj = j;
            }
        if (auto r = metresPerPixelFromTwoViews(views[bi].first, views[bi].second, views[bj].first,
                                                views[bj].second, camera, minParallaxPx))
            estimates.push_back(*r);
    }
    if (estimates.empty())
        return std::nullopt;
    std::nth_element(estimates.begin(), estimates.begin() + estimates.size() / 2, estimates.end());
    return estimates[estimates.size() / 2];
}

RobotMap RobotMapBuilder::finish() const {
    RobotMap map;
    map.trajectory = trajectory_;
    std::vector<const Track*> kept;
    for (const auto& t : tracks_)
        if (static_cast<int>(t.observations.size()) >= params_.min_observations)
            kept.push_back(&t);

    double ratio = 0;
    if (params_.metres_per_pixel) {
        ratio = *params_.metres_per_pixel;
    } else {
        std::vector<std::vector<std::pair<Eigen::Vector2d, Pose2>>> views;
        for (const Track* t : kept) {
            auto& v = views.emplace_back();
            for (const auto& o : t->observations)
                v.emplace_back(o.light.centroid_px, o.odometry);
        }
        const auto r = calibrateMetresPerPixel(views, camera_, params_.min_parallax_px);
        if (!r && !kept.empty())
            throw std::runtime_error("cannot calibrate the camera: no light was seen from two "
                                     "places far enough apart");
        ratio = r.value_or(0.0);
    }
    map.metres_per_pixel = ratio;

    int next = 1;
    for (const Track* t : kept) {
        // The view nearest the image centre suffers least from residual distortion.
        const Observation* best = &t->observations.front();
        double bestDist = 1e18;
        for (const auto& o : t->observations) {
            const double d = (o.light.centroid_px - Eigen::Vector2d(camera_.cx, camera_.cy)).norm();
            if (d < bestDist)
                bestDist = d, best = &o;
        }
        const Pose2 rel =
            lightInRobotFrame(best->light.centroid_px, best->light.angle_image, camera_, ratio);
        const Pose2 inMap = best->odometry * rel;
        RobotMapLight light;
        light.id = "l" + std::to_string(next++);
        light.pose = {inMap.t, wrapHalfTurn(inMap.theta)};
        light.index = best->row;
        light.crossing = t->crossing;
        map.lights.push_back(light);
    }
    map.map_id = computeMapId(map);
    return map;
}

} // namespace waymark
