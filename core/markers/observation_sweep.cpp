#include "markers/observation_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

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
    if (readIndex_ < readGroups_.size() && imagesPerCode_ > 0)
        return readYaws_[readGroups_[readIndex_]];
    return std::nullopt;
}

void ObservationSweep::startReading() {
    // Each code's centring yaw, kept inside the swept range (the head's).
    double lo = 0, hi = 0;
    if (!sweep_.empty()) {
        lo = *std::min_element(sweep_.begin(), sweep_.end());
        hi = *std::max_element(sweep_.begin(), sweep_.end());
    }
    std::vector<std::pair<double, std::string>> centred;
    for (const auto& [label, b] : bestYaw_)
        centred.push_back({std::clamp(b.second, lo, hi), label});
    std::sort(centred.begin(), centred.end());
    // Groups in ascending yaw (one head pass from right to left), each at its span's middle.
    for (size_t i = 0; i < centred.size();) {
        size_t j = i;
        while (j + 1 < centred.size() && centred[j + 1].first - centred[i].first <= kGroupSpan)
            ++j;
        const size_t g = readYaws_.size();
        readYaws_.push_back((centred[i].first + centred[j].first) / 2);
        readGroups_.push_back(g);
        for (size_t k = i; k <= j; ++k)
            groupOf_[centred[k].second] = g;
        i = j + 1;
    }
}

void ObservationSweep::startRetry() {
    retried_ = true;
    std::set<size_t> groups;
    for (const auto& [label, g] : groupOf_) {
        const auto o = obs_.find(label);
        const int read = o == obs_.end() ? 0 : int(o->second.samples.size());
        if (2 * read < imagesPerCode_)
            groups.insert(g);
    }
    readGroups_.assign(groups.begin(), groups.end());
    readIndex_ = 0;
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
            // Image x grows to the right, head yaw to the left.
            if (it == bestYaw_.end() || off < it->second.first)
                bestYaw_[c.label] = {off, *yaw - std::atan((mean - camera_.cx) / camera_.fx)};
        }
        if (++sweepIndex_ == sweep_.size())
            startReading();
        return;
    }
    const size_t group = readGroups_[readIndex_];
    for (const DetectedCode& c : codes) {
        const auto g = groupOf_.find(c.label);
        if (g == groupOf_.end() || g->second != group)
            continue; // this code is read in its own group's images
        CodeObservation& o = obs_[c.label];
        o.label = c.label;
        o.size_m = codeSize_;
        o.samples.push_back({c.corners, *yaw});
    }
    if (++readCount_ >= imagesPerCode_)
        ++readIndex_, readCount_ = 0;
    if (readIndex_ == readGroups_.size() && !retried_)
        startRetry();
}

LocalMapBuild ObservationSweep::finish() const {
    std::vector<CodeObservation> list;
    for (const auto& [label, o] : obs_)
        list.push_back(o);
    return buildLocalMap(name_, list, camera_, cameraHeight_);
}

} // namespace waymark
