#pragma once

#include "lights/light_detector.hpp"
#include "lights/robot_map.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace waymark {

struct RobotMapBuilderParams {
    LightDetectorParams detector;
    int min_observations = 2;         // a light must be seen in this many frames in a row
    double max_jump_px = 80.0;        // a larger centroid jump between frames starts a new light
    int max_gap_frames = 1;           // frames without detection a track survives
    double min_parallax_px = 30.0;    // views this far apart calibrate the metres-per-pixel ratio
    double trajectory_spacing = 0.05; // metres (or 0.05 rad) between recorded trajectory rows
    std::optional<double> metres_per_pixel; // known ratio: skip calibration
};

// Builds the robot map while the operator drives (paper §3): records the odometry trajectory,
// follows each light across frames, calibrates the metres-per-pixel ratio from two views of
// the same light, and records each light once per pass with its trajectory row and the
// operator's crossing label.
// A light record while it is being learned: where the robot stood (odometry frame) when it saw
// the light nearest the image centre. finish() places it exactly once the ratio is calibrated;
// this is what a live view can draw before.
struct LiveLightRecord {
    std::string id; // the id finish() gives it ("l1", "l2", ...)
    double t = 0.0; // robot time of that view
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    std::optional<std::string> crossing;
};

class RobotMapBuilder {
  public:
    RobotMapBuilder(CameraIntrinsics camera, RobotMapBuilderParams params = {});

    // Records an odometry sample; returns the trajectory row the next frames refer to.
    size_t addOdometry(double t, const Pose2& odometry);

    // Processes a ceiling image taken at the latest odometry sample; returns what detection saw.
    DetectionOutcome addFrame(const cv::Mat& image);

    // Labels the light under the robot (or the last one passed) as crossing `label`.
    // Returns false when no light has been seen yet.
    bool markCrossing(const std::string& label);

    // Returns the map learned so far: every finished or open light, a content map_id.
    // Throws std::runtime_error when the ratio could not be calibrated.
    RobotMap finish() const;

    size_t frameCount() const { return frames_; }
    // Returns the number of trajectory rows recorded so far.
    size_t rowCount() const { return trajectory_.size(); }
    size_t trackCount() const { return tracks_.size(); }
    // Returns the light records that left the view since the last call (those finish() keeps,
    // with its ids), then any returned before whose crossing label was given since.
    std::vector<LiveLightRecord> takeLiveUpdates();

  private:
    struct Observation {
        size_t row;     // trajectory row of the frame
        Pose2 odometry; // odometry pose of the frame (exact, not the thinned trajectory)
        LightDetection light;
    };
    struct Track {
        std::vector<Observation> observations;
        std::optional<std::string> crossing;
        size_t lastFrame = 0;
    };

    CameraIntrinsics camera_;
    RobotMapBuilderParams params_;
    std::vector<TrajectoryPoint> trajectory_;
    TrajectoryPoint latest_;
    bool haveLatest_ = false;
    bool latestRecorded_ = false;
    std::vector<Track> tracks_;
    bool trackOpen_ = false;
    size_t frames_ = 0;
    // takeLiveUpdates: tracks looked at so far, the ids given, a label given to one of them.
    size_t liveTracks_ = 0;
    std::vector<int> liveIds_; // per track looked at: its light number, 0 when not kept
    int liveNext_ = 1;
    std::optional<size_t> relabelled_;
};

// Returns the median of the per-light ratio estimates of these tracks' views, or nullopt.
std::optional<double> calibrateMetresPerPixel(
    const std::vector<std::vector<std::pair<Eigen::Vector2d, Pose2>>>& viewsPerLight,
    const CameraIntrinsics& camera, double minParallaxPx);

} // namespace waymark
