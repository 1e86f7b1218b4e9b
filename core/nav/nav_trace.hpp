#pragma once

#include "geometry/pose2.hpp"

#include <optional>
#include <string>

namespace waymark {

// One thing the navigation did about a light, kept so that a failed drive can be read:
// `kind` is "corrected" (a light fixed the pose), "corrected-partial" (a tube cut by the
// frame's border fixed the heading and the offset across it), "rejected" (a light was seen but
// refused: `reason` says why), "no-light" (an image taken for a landmark held no light) or "passed"
// (a landmark was left behind without a correction).
struct NavTraceEvent {
    double t = 0.0; // robot time of the image (or of the passing)
    std::string kind;
    std::string record;            // the map light record concerned
    std::string runner_up;         // "ambiguous": the other record that fitted
    Pose2 estimate;                // the estimate at that time
    std::optional<Pose2> measured; // the pose the light implied
    double since_fix_m = 0.0;      // odometry distance since the last correction
    double gate_m = 0.0;           // the distance gate in force
    std::string reason;
    double gate_rad = 0.0; // the heading gate in force
    std::string chart;     // the record whose chart the estimate was in (the anchor)
};

} // namespace waymark
