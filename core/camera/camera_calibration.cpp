#include "camera/camera_calibration.hpp"

#include "base/input_error.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>
#include <iterator>
#include <regex>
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

namespace {

// Reads the small opencv-matrix `name`, checking its shape first: OpenCV allocates
// rows x cols before it reads the data, so a corrupt "rows" would ask for gigabytes (found by
// fuzzing). An absent node gives an empty matrix.
cv::Mat readSmallMatrix(const cv::FileStorage& fs, const char* name, int maxElements,
                        const std::string& source) {
    cv::FileNode node, rows, cols, data;
    cv::Mat m;
    try {
        node = fs[name];
        if (node.empty() || node.isNone())
            return m;
        if (node.isMap()) {
            rows = node["rows"];
            cols = node["cols"];
            data = node["data"];
        }
    } catch (const std::exception& e) { // cv::Exception, and std ones from its parser
        throw InputError(source, name, std::string("not an OpenCV matrix: ") + e.what());
    }
    if (!node.isMap() || !rows.isInt() || !cols.isInt() || !data.isSeq())
        throw InputError(source, name, "expected an opencv-matrix with rows, cols and data");
    const long long n = static_cast<long long>(static_cast<int>(rows)) * static_cast<int>(cols);
    if (static_cast<int>(rows) <= 0 || static_cast<int>(cols) <= 0 || n > maxElements ||
        static_cast<long long>(data.size()) != n)
        throw InputError(source, name,
                         "expected at most " + std::to_string(maxElements) +
                             " elements, as many in data as rows x cols");
    try {
        node >> m;
    } catch (const std::exception& e) { // cv::Exception, and std ones from its parser
        throw InputError(source, name, std::string("not an OpenCV matrix: ") + e.what());
    }
    return m;
}

// Reads the intrinsics from an open FileStorage; `source` names it in messages.
CameraIntrinsics intrinsicsFromStorage(cv::FileStorage& fs, const std::string& source) {
    cv::Mat k = readSmallMatrix(fs, "camera_matrix", 9, source);
    cv::Mat dist = readSmallMatrix(fs, "distortion_coefficients", 5, source);
    if (k.rows != 3 || k.cols != 3)
        throw InputError(source, "camera_matrix", "expected a 3x3 matrix");
    if (dist.total() < 4 || dist.total() > 5)
        throw InputError(source, "distortion_coefficients", "expected 4 or 5 coefficients");
    k.convertTo(k, CV_64F);
    dist.convertTo(dist, CV_64F);
    if (!cv::checkRange(k) || !cv::checkRange(dist))
        throw InputError(source, "camera_matrix", "expected finite numbers");
    if (!(k.at<double>(0, 0) > 0) || !(k.at<double>(1, 1) > 0))
        throw InputError(source, "camera_matrix", "expected positive focal lengths fx and fy");
    const cv::FileNode w = fs["image_width"], h = fs["image_height"];
    if (!w.isInt() || !h.isInt())
        throw InputError(source, "image_width", "expected integer image_width and image_height");
    const cv::Size size{static_cast<int>(w), static_cast<int>(h)};
    if (size.width <= 0 || size.height <= 0)
        throw InputError(source, "image_width", "expected positive image_width and image_height");
    return intrinsicsFromOpenCv(k, dist, size);
}

} // namespace

CameraIntrinsics readCameraYaml(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path, "", "cannot open the file");
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    return parseCameraYaml(text, path);
}

namespace {

// Whether `text` keeps to the calibration layout cameraYaml() writes (and OpenCV's sample):
// a %YAML line, one ---, `key: scalar` lines, and opencv-matrix maps of rows, cols, dt and a
// data list (which may run over lines). OpenCV 4.6's parser loops for ever on some malformed
// text (tests/fuzz/camera_yaml found several shapes), so it only ever sees text like this.
// The longest line a calibration file may have; OpenCV wraps its data lists far shorter.
constexpr std::size_t kMaxCalibrationLine = 2048;

bool hasCalibrationLayout(const std::string& text, std::string& why) {
    static const std::regex header(R"(%YAML[: ]1\.[0-9][ \t\r]*)");
    static const std::regex marker(R"(---[ \t\r]*)");
    static const std::regex blank(R"([ \t\r]*(#.*)?)");
    static const std::regex scalar(
        R"([A-Za-z_][A-Za-z0-9_]*:[ \t]*([-+0-9.eE]+|"[^"]*"|[A-Za-z0-9_.:-]*|!!opencv-matrix)[ \t\r]*)");
    static const std::regex field(
        R"([ \t]+(rows|cols):[ \t]*[0-9]+[ \t\r]*|[ \t]+dt:[ \t]*[a-z][ \t\r]*)");
    static const std::regex dataStart(
        R"([ \t]+data:[ \t]*\[([-+0-9.eEnaifNAIF, \t]*)(\])?[ \t\r]*)");
    static const std::regex dataMore(R"([ \t]+([-+0-9.eEnaifNAIF, \t]*)(\])?[ \t\r]*)");
    std::size_t lineNo = 0, markers = 0;
    bool inData = false;
    for (std::size_t at = 0; at <= text.size(); ++lineNo) {
        std::size_t end = text.find('\n', at);
        if (end == std::string::npos)
            end = text.size();
        // libstdc++'s std::regex recurses once per character: a 30 kB line overflowed the
        // stack (found by tests/fuzz/camera_yaml), so longer lines never reach it.
        if (end - at > kMaxCalibrationLine) {
            why = "line " + std::to_string(lineNo + 1) + " is longer than " +
                  std::to_string(kMaxCalibrationLine) + " characters";
            return false;
        }
        const std::string line = text.substr(at, end - at);
        at = end + 1;
        std::smatch m;
        bool ok = false;
        if (lineNo == 0) {
            ok = std::regex_match(line, header);
        } else if (inData) {
            ok = std::regex_match(line, m, dataMore);
            inData = ok && !m[2].matched;
        } else if (std::regex_match(line, marker)) {
            ok = ++markers == 1;
        } else if (std::regex_match(line, m, dataStart)) {
            ok = true;
            inData = !m[2].matched;
        } else {
            ok = std::regex_match(line, blank) || std::regex_match(line, scalar) ||
                 std::regex_match(line, field);
        }
        if (!ok) {
            why = "line " + std::to_string(lineNo + 1) +
                  (lineNo == 0 ? " is not a %YAML:1.x header" : " is not of a calibration file");
            return false;
        }
    }
    if (inData)
        why = "a data list is not closed";
    return !inData;
}

} // namespace

CameraIntrinsics parseCameraYaml(const std::string& text, const std::string& source) {
    if (std::string why; !hasCalibrationLayout(text, why))
        throw InputError(source, "", "not a camera calibration: " + why);
    cv::FileStorage fs;
    bool opened = false;
    try {
        // FileStorage takes the text itself with MEMORY; the format is guessed from it.
        opened = !text.empty() && fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    } catch (const std::exception& e) { // cv::Exception, and std ones from its parser
        throw InputError(source, "", std::string("not OpenCV FileStorage YAML: ") + e.what());
    }
    if (!opened)
        throw InputError(source, "", "not OpenCV FileStorage YAML");
    return intrinsicsFromStorage(fs, source);
}

} // namespace waymark
