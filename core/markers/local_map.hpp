#pragma once

#include "markers/code_averaging.hpp"
#include "markers/marker_map.hpp"

#include <string>
#include <vector>

namespace waymark {

// The images of one code gathered during the head sweep at an observation point.
struct CodeObservation {
    std::string label;
    double size_m = 0.08;
    double height_m = 0.55;
    std::vector<CodeSample> samples;
};

struct RejectedCode {
    std::string label;
    std::string reason;
};

// A local map and the codes the confidence check left out.
struct LocalMapBuild {
    LocalMap map;
    std::vector<RejectedCode> rejected;
};

// Returns the first "P<n>" (n = 1, 2, ...) no local map in `existing` is named.
std::string automaticObservationPointName(const std::vector<LocalMap>& existing);

// Returns the local map of observation point `name`: each code's averaged planar pose in the
// body frame at the point. Observations with the same label (a code seen at two sweep yaws)
// are averaged together; rejected codes are listed with their reason.
LocalMapBuild buildLocalMap(const std::string& name, const std::vector<CodeObservation>& codes,
                            const CameraIntrinsics& camera, double camera_height,
                            const CodeAveragingParams& params = {});

} // namespace waymark
