#pragma once

#include "camera/camera_model.hpp"
#include "markers/code_detector.hpp"
#include "markers/local_map.hpp"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace waymark {

// Learning at one observation point (paper §III-B), one image at a time so a caller can spread
// it over control ticks: a head sweep over `sweep_yaws`, then `images_per_code` images with the
// head turned to centre each code (from the sweep image where it was nearest the centre; codes
// whose centring yaws lie within `kGroupSpan` share their images), then, for a code read in
// fewer than half of its images (a marginal code: far, oblique), once more as many images at
// its yaw, so its averaging has the evidence to pass or fail on its spread rather than on a
// count. The caller takes each image at nextYaw() and hands its codes back.
class ObservationSweep {
  public:
    // Prepares the sweep of point `name`; codes are recorded with side `code_size` metres.
    ObservationSweep(std::string name, std::vector<double> sweep_yaws, int images_per_code,
                     double code_size, const CameraIntrinsics& camera, double camera_height);

    // Returns the head yaw of the next image to take, nothing when the sweep is complete.
    std::optional<double> nextYaw() const;
    // Records the codes decoded in the image taken at nextYaw().
    void addImage(const std::vector<DetectedCode>& codes);
    // Returns the local map of the point (valid once nextYaw() is empty).
    LocalMapBuild finish() const;

    const std::string& name() const { return name_; }
    int images() const { return images_; }

    // Centring yaws within this span (rad) share one group of images.
    static constexpr double kGroupSpan = 0.2;

  private:
    void startReading();
    void startRetry();

    std::string name_;
    std::vector<double> sweep_;
    int imagesPerCode_;
    double codeSize_;
    CameraIntrinsics camera_;
    double cameraHeight_;
    size_t sweepIndex_ = 0;
    std::map<std::string, std::pair<double, double>> bestYaw_; // label -> (offset px, yaw)
    std::map<std::string, size_t> groupOf_;                    // label -> index in readYaws_
    std::vector<double> readYaws_; // phase 2 (then the retries): one yaw per group
    std::vector<size_t> readGroups_;
    size_t readIndex_ = 0;
    int readCount_ = 0; // images taken at readYaws_[readGroups_[readIndex_]]
    bool retried_ = false;
    std::map<std::string, CodeObservation> obs_;
    int images_ = 0;
};

} // namespace waymark
