#include "camera/camera_calibration.hpp"

#include "base/input_error.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace waymark {

std::optional<std::vector<cv::Point2f>> findChessboard(const cv::Mat& gray,
                                                       const ChessboardSpec& board) {
    std::vector<cv::Point2f> corners;
    const cv::Size pattern(board.cols, board.rows);
    const int flags =
        cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK;
    if (!cv::findChessboardCorners(gray, pattern, corners, flags))
        return std::nullopt;
    cv::cornerSubPix(gray, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 1e-3));
    return corners;
}

CalibrationResult calibrateFromViews(const std::vector<std::vector<cv::Point2f>>& views,
                                     cv::Size imageSize, const ChessboardSpec& board) {
    if (views.size() < 3)
        throw std::invalid_argument("calibration needs at least 3 chessboard views, got " +
                                    std::to_string(views.size()));
    // The board's corners in its own plane, row by row as findChessboardCorners lists them.
    std::vector<cv::Point3f> model;
    for (int r = 0; r < board.rows; ++r)
        for (int c = 0; c < board.cols; ++c)
            model.emplace_back(float(c * board.square_m), float(r * board.square_m), 0.f);
    const std::vector<std::vector<cv::Point3f>> objects(views.size(), model);
    cv::Mat k, dist;
    std::vector<cv::Mat> rvecs, tvecs;
    CalibrationResult out;
    out.rms_px = cv::calibrateCamera(objects, views, imageSize, k, dist, rvecs, tvecs);
    out.views = int(views.size());
    out.camera = intrinsicsFromOpenCv(k, dist, imageSize);
    return out;
}

std::string cameraYaml(const CalibrationResult& result) {
    cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    fs << "image_width" << result.camera.width;
    fs << "image_height" << result.camera.height;
    fs << "camera_matrix" << cv::Mat(result.camera.cameraMatrix());
    fs << "distortion_coefficients" << result.camera.distortion();
    fs << "avg_reprojection_error" << result.rms_px;
    fs << "views" << result.views;
    return fs.releaseAndGetString();
}

CameraIntrinsics readCameraYaml(const std::string& path) {
    cv::FileStorage fs;
    try {
        if (!fs.open(path, cv::FileStorage::READ))
            throw InputError(path, "", "cannot open the file");
    } catch (const cv::Exception& e) {
        throw InputError(path, "", std::string("not OpenCV FileStorage YAML: ") + e.what());
    }
    cv::Mat k, dist;
    fs["camera_matrix"] >> k;
    fs["distortion_coefficients"] >> dist;
    if (k.rows != 3 || k.cols != 3)
        throw InputError(path, "camera_matrix", "expected a 3x3 matrix");
    if (dist.total() < 4 || dist.total() > 5)
        throw InputError(path, "distortion_coefficients", "expected 4 or 5 coefficients");
    k.convertTo(k, CV_64F);
    dist.convertTo(dist, CV_64F);
    const cv::Size size{static_cast<int>(fs["image_width"]), static_cast<int>(fs["image_height"])};
    if (size.width <= 0 || size.height <= 0)
        throw InputError(path, "image_width", "expected positive image_width and image_height");
    return intrinsicsFromOpenCv(k, dist, size);
}

} // namespace waymark
