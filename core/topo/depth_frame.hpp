#pragma once

#include "camera/camera_model.hpp"

#include <opencv2/core.hpp>

namespace waymark {

// A depth image from the robot's depth camera (a Kinect-like sensor looking forward): depth
// along the optical axis in metres, 0 where the sensor measured nothing (gaps). `first_row` is
// the image row of depth's first row, since a driver may deliver only a band of rows around the
// optical centre; `camera` is the full image's pinhole model (no distortion).
struct DepthFrame {
    double t = 0.0;
    cv::Mat1f depth;
    int first_row = 0;
    CameraIntrinsics camera;
};

} // namespace waymark
