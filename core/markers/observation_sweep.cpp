#include "markers/observation_sweep.hpp"

#include <cmath>

namespace waymark {

ObservationSweep::ObservationSweep(std::string name, std::vector<double> sweep_yaws,
                                   int images_per_code, double code_size,
                                   const CameraIntrinsics& camera, double camera_height)
    : name_(std::move(name)), sweep_(std::move(sweep_yaws)), imagesPerCode_(images_per_code),
      codeSize_(code_size), camera_(camera), cameraHeight_(camera_height) {
    if (sweep_.empty())
        startReading();
}

std::optional<double> ObservationSweep::nextYaw() const {
    if (sweepIndex_ < sweep_.size())
        return sweep_[sweepIndex_];
    if (readIndex_ < readYaws_.size() && imagesPerCode_ > 0)
        return readYaws_[readIndex_];
    return std::nullopt;
}

void ObservationSweep::startReading() {
    // Ascending yaw order, as a std::set gives it: one head pass from right to left.
    std::set<double> yaws;
    for (const auto& [label, b] : bestYaw_)
        yaws.insert(b.second);
    readYaws_.assign(yaws.begin(), yaws.end());
}

void ObservationSweep::addImage(const std::vector<DetectedCode>& codes) {
    const auto yaw = nextYaw();
    if (!yaw)
        return;
    ++images_;
    if (sweepIndex_ < sweep_.size()) {
        for (const DetectedCode& c : codes) {
            double mean = 0;
            for (const auto& p : c.corners)
                mean += p.x() / 4.0;
            const double off = std::abs(mean - camera_.cx);
            auto it = bestYaw_.find(c.label);
            if (it == bestYaw_.end() || off < it->second.first)
                bestYaw_[c.label] = {off, *yaw};
        }
        if (++sweepIndex_ == sweep_.size())
            startReading();
        return;
    }
    for (const DetectedCode& c : codes) {
        const auto b = bestYaw_.find(c.label);
        if (b == bestYaw_.end() || b->second.second != *yaw)
            continue; // this code is read at its own best yaw
        CodeObservation& o = obs_[c.label];
        o.label = c.label;
        o.size_m = codeSize_;
        o.samples.push_back({c.corners, *yaw});
    }
    if (++readCount_ >= imagesPerCode_)
        ++readIndex_, readCount_ = 0;
}

LocalMapBuild ObservationSweep::finish() const {
    std::vector<CodeObservation> list;
    for (const auto& [label, o] : obs_)
        list.push_back(o);
    return buildLocalMap(name_, list, camera_, cameraHeight_);
}

} // namespace waymark
