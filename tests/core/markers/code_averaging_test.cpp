#include "markers/code_averaging.hpp"
#include "markers/code_pose.hpp"
#include "markers/head_geometry.hpp"
#include "markers/local_map.hpp"
#include "synthetic_marker_world.hpp"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <random>

using namespace waymark;
using namespace waymark::testing;

namespace {

constexpr double kCameraHeight = 0.45;

// Projects the code's corners (DetectedCode order) through the camera with cv::projectPoints.
std::array<Eigen::Vector2d, 4> project(const Pose2& code_in_body, double head_yaw,
                                       const CameraIntrinsics& cam) {
    const Eigen::Isometry3d cam_from_code =
        bodyFromCamera(head_yaw, kCameraHeight).inverse() * bodyFromCode(code_in_body, 0.55);
    std::vector<cv::Point3d> obj;
    for (const auto& c : codeCornersInCodeFrame(0.08)) {
        const Eigen::Vector3d p = cam_from_code * c;
        obj.emplace_back(p.x(), p.y(), p.z());
    }
    std::vector<cv::Point2d> img;
    cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(cam.cameraMatrix()),
                      cam.distortion(), img);
    std::array<Eigen::Vector2d, 4> out;
    for (size_t i = 0; i < 4; ++i)
        out[i] = {img[i].x, img[i].y};
    return out;
}

// `n` images at each head yaw, every corner coordinate moved by N(0, sd) pixels (seeded).
std::vector<CodeSample> samples(const Pose2& code_in_body, const std::vector<double>& yaws, int n,
                                double sd, unsigned seed) {
    const CameraIntrinsics cam = pinholeHeadCamera();
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, sd);
    std::vector<CodeSample> out;
    for (double yaw : yaws) {
        const auto exact = project(code_in_body, yaw, cam);
        for (int k = 0; k < n; ++k) {
            CodeSample s;
            s.head_yaw = yaw;
            for (size_t i = 0; i < 4; ++i)
                s.corners[i] = exact[i] + Eigen::Vector2d(noise(rng), noise(rng));
            out.push_back(s);
        }
    }
    return out;
}

} // namespace

TEST(CodeAveraging, NoiseFreeSamplesGiveTheExactPose) {
    const Pose2 truth(1.0, 0.3, kPi - 0.3);
    const auto s = samples(truth, {0.2, 0.35}, 3, 0.0, 1);
    const auto avg = averageCodeSamples("A01", s, 0.08, 0.55, pinholeHeadCamera(), kCameraHeight);
    ASSERT_TRUE(avg.code) << avg.rejection;
    EXPECT_NEAR((avg.code->pose.t - truth.t).norm(), 0, 1e-6);
    EXPECT_NEAR(angleDiff(avg.code->pose.theta, truth.theta), 0, 1e-6);
    EXPECT_NEAR(avg.code->corner_sd_px, 0, 1e-9);
    EXPECT_EQ(avg.code->samples, 6);
}

// 15 images with 0.3 px corner noise at 1.2 m: the mean is within 1 cm and 2 degrees, and the
// confidence index estimates the noise (RMS of a 2-D deviation: sqrt(2) x 0.3 px).
TEST(CodeAveraging, NoisySamplesAverageNearTheTruth) {
    const Pose2 truth(1.2, -0.2, kPi + 0.2);
    const auto s = samples(truth, {-0.15}, 15, 0.3, 7);
    const auto avg = averageCodeSamples("A02", s, 0.08, 0.55, pinholeHeadCamera(), kCameraHeight);
    ASSERT_TRUE(avg.code) << avg.rejection;
    EXPECT_LT((avg.code->pose.t - truth.t).norm(), 0.01);
    EXPECT_LT(std::abs(angleDiff(avg.code->pose.theta, truth.theta)), 2.0 * kPi / 180);
    EXPECT_NEAR(avg.code->corner_sd_px, 0.3 * std::sqrt(2.0), 0.1);
    std::cout << "yaw error " << angleDiff(avg.code->pose.theta, truth.theta) * 180 / kPi
              << " deg, " << avg.yaw_outliers << " of 15 images left out of the yaw mean\n";
}

// A yaw wraps at pi: the circular mean of poses around theta = pi stays at pi.
TEST(CodeAveraging, CircularMeanAcrossTheWrap) {
    const Pose2 truth(1.0, 0.0, kPi);
    const auto s = samples(truth, {0.0}, 15, 0.3, 3);
    const auto avg = averageCodeSamples("A03", s, 0.08, 0.55, pinholeHeadCamera(), kCameraHeight);
    ASSERT_TRUE(avg.code);
    EXPECT_LT(std::abs(angleDiff(avg.code->pose.theta, kPi)), 2.0 * kPi / 180);
}

TEST(CodeAveraging, RejectsLargeCornerSpread) {
    const auto s = samples(Pose2(1.0, 0.0, kPi), {0.0}, 15, 3.0, 5);
    const auto avg = averageCodeSamples("A04", s, 0.08, 0.55, pinholeHeadCamera(), kCameraHeight);
    EXPECT_FALSE(avg.code);
    EXPECT_NE(avg.rejection.find("corner spread"), std::string::npos) << avg.rejection;
}

// The same 0.5 px jitter that is fine at 1 m moves a code 3.5 m away by centimetres: the
// position spread rejects it although the pixel index is within its limit.
TEST(CodeAveraging, RejectsFarCodeByPositionSpread) {
    const CameraIntrinsics cam = pinholeHeadCamera();
    CodeAveragingParams p;
    p.proven_view_margin = 0; // the spread alone
    const auto near = averageCodeSamples("N", samples(Pose2(1.0, 0.0, kPi), {0.0}, 15, 0.5, 9),
                                         0.08, 0.55, cam, kCameraHeight, p);
    const auto far = averageCodeSamples("F", samples(Pose2(3.5, 0.0, kPi), {0.0}, 15, 0.5, 9), 0.08,
                                        0.55, cam, kCameraHeight, p);
    ASSERT_TRUE(near.code) << near.rejection;
    EXPECT_FALSE(far.code);
    EXPECT_NE(far.rejection.find("position spread"), std::string::npos) << far.rejection;
    std::cout << "position sd at 1 m: " << near.position_sd_m
              << " m, at 3.5 m: " << far.position_sd_m << " m\n";
}

// A clean read from beyond the proven view (2.5 m and 45 deg for 8 cm, with the 1.2 margin: 3 m
// and 54 deg) is not mapped, however well its images agree; just inside the margin it is.
TEST(CodeAveraging, RejectsReadsBeyondTheProvenView) {
    const CameraIntrinsics cam = pinholeHeadCamera();
    const auto far = averageCodeSamples("F", samples(Pose2(3.2, 0.0, kPi), {0.0}, 15, 0.0, 1), 0.08,
                                        0.55, cam, kCameraHeight);
    EXPECT_FALSE(far.code);
    EXPECT_EQ(far.rejection, "beyond the proven range: 3.2 m away, 3 m at most");
    const double a60 = 60 * kPi / 180, a50 = 50 * kPi / 180;
    const auto oblique =
        averageCodeSamples("O", samples(Pose2(1.2, 0.0, kPi + a60), {0.0}, 15, 0.0, 1), 0.08, 0.55,
                           cam, kCameraHeight);
    EXPECT_FALSE(oblique.code);
    EXPECT_EQ(oblique.rejection, "seen too obliquely: 60 deg from its face, 54 deg at most");
    const auto inside =
        averageCodeSamples("I", samples(Pose2(1.2, 0.0, kPi + a50), {0.0}, 15, 0.0, 1), 0.08, 0.55,
                           cam, kCameraHeight);
    EXPECT_TRUE(inside.code) << inside.rejection;
}

TEST(CodeAveraging, RejectsTooFewSamples) {
    const auto s = samples(Pose2(1.0, 0.0, kPi), {0.0}, 3, 0.1, 5);
    const auto avg = averageCodeSamples("A05", s, 0.08, 0.55, pinholeHeadCamera(), kCameraHeight);
    EXPECT_FALSE(avg.code);
    EXPECT_NE(avg.rejection.find("too few"), std::string::npos);
}

// Images of one code from different head yaws put its corners elsewhere in the image; the
// spread is measured per yaw, so a noise-free sweep has spread 0.
TEST(CodeAveraging, CornerSpreadIsPerHeadYaw) {
    const auto s = samples(Pose2(1.0, 0.2, kPi), {-0.2, 0.0, 0.3}, 2, 0.0, 1);
    const auto spread = cornerSpreadPx(s);
    ASSERT_TRUE(spread);
    EXPECT_NEAR(*spread, 0.0, 1e-9);
    std::vector<CodeSample> one_each = {s[0], s[2], s[4]};
    EXPECT_FALSE(cornerSpreadPx(one_each));
}

TEST(LocalMap, BuildsFromSweepObservations) {
    const CameraIntrinsics cam = pinholeHeadCamera();
    std::vector<CodeObservation> obs;
    obs.push_back({"A01", 0.08, 0.55, samples(Pose2(1.0, 0.5, kPi), {0.4}, 8, 0.2, 1)});
    obs.push_back({"A02", 0.08, 0.55, samples(Pose2(0.5, -1.0, kPi / 2), {-1.1}, 15, 4.0, 2)});
    // A01 seen again at the next sweep yaw: merged with the first images.
    obs.push_back({"A01", 0.08, 0.55, samples(Pose2(1.0, 0.5, kPi), {0.0}, 7, 0.2, 3)});
    const LocalMapBuild b = buildLocalMap("Kitchen", obs, cam, kCameraHeight);
    EXPECT_EQ(b.map.observation_point, "Kitchen");
    ASSERT_EQ(b.map.codes.size(), 1u);
    EXPECT_EQ(b.map.codes[0].label, "A01");
    EXPECT_EQ(b.map.codes[0].samples, 15);
    EXPECT_LT((b.map.codes[0].pose.t - Eigen::Vector2d(1.0, 0.5)).norm(), 0.01);
    ASSERT_EQ(b.rejected.size(), 1u);
    EXPECT_EQ(b.rejected[0].label, "A02");
}

TEST(LocalMap, AutomaticNames) {
    std::vector<LocalMap> maps(3);
    maps[0].observation_point = "P1";
    maps[1].observation_point = "Kitchen";
    maps[2].observation_point = "P3";
    EXPECT_EQ(automaticObservationPointName(maps), "P2");
    maps[1].observation_point = "P2";
    EXPECT_EQ(automaticObservationPointName(maps), "P4");
    EXPECT_EQ(automaticObservationPointName({}), "P1");
}

// Near head-on, each image's planar pose has a mirror twin a few degrees away that noise makes
// win in some images: averaged image by image, the face is pulled toward the twins (or the
// medoid's side of them). One pose fitted to every image's corners is not.
TEST(CodeAveraging, AHeadOnFaceIsFittedOverAllImages) {
    const CameraIntrinsics cam = pinholeHeadCamera();
    CodeAveragingParams perImage;
    perImage.fit_over_images = false;
    double sqFit = 0.0, sqPerImage = 0.0;
    int n = 0;
    for (unsigned seed = 1; seed <= 10; ++seed)
        for (const double viewDeg : {2.0, 5.0, 9.0, 13.0})
            for (const double d : {1.5, 2.0, 2.4}) {
                const double view = viewDeg * kPi / 180;
                const Pose2 truth(d, 0.0, kPi + view);
                const auto s = samples(truth, {-0.1, 0.1}, 8, 0.15, seed * 100 + unsigned(viewDeg));
                const auto fit = averageCodeSamples("H", s, 0.08, 0.55, cam, kCameraHeight);
                const auto avg =
                    averageCodeSamples("H", s, 0.08, 0.55, cam, kCameraHeight, perImage);
                ASSERT_TRUE(fit.code && avg.code) << fit.rejection << avg.rejection;
                sqFit += std::pow(angleDiff(fit.code->pose.theta, truth.theta), 2);
                sqPerImage += std::pow(angleDiff(avg.code->pose.theta, truth.theta), 2);
                ++n;
            }
    const double rmsFit = std::sqrt(sqFit / n), rmsPerImage = std::sqrt(sqPerImage / n);
    std::cout << "head-on face error RMS over " << n << " reads: fitted " << rmsFit * 180 / kPi
              << " deg, per-image average " << rmsPerImage * 180 / kPi << " deg\n";
    EXPECT_LT(rmsFit, 0.5 * rmsPerImage);
}
