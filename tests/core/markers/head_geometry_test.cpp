#include "markers/head_geometry.hpp"

#include <gtest/gtest.h>

using namespace waymark;

// Hand-worked: a code 1 m straight ahead, facing the robot, 0.10 m above a camera at 0.45 m,
// is 1 m along the camera's z and 0.10 m up (-y in OpenCV's camera frame).
TEST(HeadGeometry, CodeAheadInCameraFrame) {
    const Eigen::Isometry3d body_from_code = bodyFromCode(Pose2(1.0, 0.0, kPi), 0.55);
    const Eigen::Isometry3d cam_from_code = bodyFromCamera(0.0, 0.45).inverse() * body_from_code;
    EXPECT_NEAR((cam_from_code.translation() - Eigen::Vector3d(0, -0.10, 1.0)).norm(), 0, 1e-12);
    // The face looks back at the camera: code z along camera -z.
    EXPECT_NEAR(cam_from_code.linear().col(2).z(), -1.0, 1e-12);
    // Head turned left by pi/2: a code 1 m to the left is straight ahead of the camera.
    const Eigen::Isometry3d left =
        bodyFromCamera(kPi / 2, 0.45).inverse() * bodyFromCode(Pose2(0.0, 1.0, -kPi / 2), 0.55);
    EXPECT_NEAR((left.translation() - Eigen::Vector3d(0, -0.10, 1.0)).norm(), 0, 1e-12);
}

// bodyFromCode -> camera_from_code -> planarCodeInBody returns the planar pose for any head yaw.
TEST(HeadGeometry, PlanarPoseRoundTrip) {
    for (double yaw : {-1.2, -0.4, 0.0, 0.3, 1.0})
        for (const Pose2& p :
             {Pose2(1.2, 0.3, 2.8), Pose2(0.4, -1.5, 1.9), Pose2(-0.5, 2.0, -1.0)}) {
            const Eigen::Isometry3d cam_from_code =
                bodyFromCamera(yaw, 0.45).inverse() * bodyFromCode(p, 0.55);
            const Pose2 back = planarCodeInBody(cam_from_code, yaw, 0.45);
            EXPECT_NEAR((back.t - p.t).norm(), 0, 1e-12) << yaw;
            EXPECT_NEAR(angleDiff(back.theta, p.theta), 0, 1e-12) << yaw;
        }
}
