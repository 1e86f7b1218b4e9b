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
// it over control ticks: a head sweep over `sweep_yaws`, then `images_per_code` images at the
// yaw where each code was seen nearest the image centre (images at one yaw serve every code
// whose best yaw it is). The caller takes each image at nextYaw() and hands its codes back.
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

  private:
    void startReading();

    std::string name_;
    std::vector<double> sweep_;
    int imagesPerCode_;
    double codeSize_;
    CameraIntrinsics camera_;
    double cameraHeight_;
    size_t sweepIndex_ = 0;
    std::map<std::string, std::pair<double, double>> bestYaw_; // label -> (offset px, yaw)
    std::vector<double> readYaws_;                             // phase 2: distinct best yaws
    size_t readIndex_ = 0;
    int readCount_ = 0; // images taken at readYaws_[readIndex_]
    std::map<std::string, CodeObservation> obs_;
    int images_ = 0;
};

} // namespace waymark
