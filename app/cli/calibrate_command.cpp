#include "cli_app.hpp"
#include "cli_args.hpp"

#include "base/json_file.hpp"
#include "camera/camera_calibration.hpp"

#include <opencv2/imgcodecs.hpp>

#include <iostream>
#include <regex>

namespace waymark::cli {

namespace {
constexpr const char* kCalibrateUsage =
    R"(usage: waymark-cli calibrate IMAGE... --board COLSxROWS --square METRES -o camera.yaml

Calibrates a camera from views of a printed chessboard and writes OpenCV FileStorage YAML
(image_width, image_height, camera_matrix, distortion_coefficients [k1 k2 p1 p2 k3],
avg_reprojection_error, views), as OpenCV's calibration sample and ROS tools write it.

options:
  --board COLSxROWS  inner corners per row and per column, e.g. 9x6 (default 9x6)
  --square METRES    side of one square (default 0.025)
  -o FILE            the YAML to write (replaced atomically)

Views where the whole board is not found are skipped with a message. Exit status 2 when an
image cannot be read, images differ in size, or fewer than 3 views show the board.
)";

ChessboardSpec parseBoard(const Args& args) {
    ChessboardSpec board;
    if (const auto b = args.get("--board")) {
        std::smatch m;
        if (!std::regex_match(*b, m, std::regex(R"((\d+)[xX](\d+))")))
            throw UsageError("--board needs COLSxROWS (inner corners), e.g. 9x6, got '" + *b + "'");
        board.cols = std::stoi(m[1]);
        board.rows = std::stoi(m[2]);
        if (board.cols < 2 || board.rows < 2)
            throw UsageError("--board needs at least 2x2 inner corners");
    }
    if (const auto s = args.get("--square"))
        board.square_m = parsePositiveLength("--square", *s);
    return board;
}
} // namespace

int calibrateCommand(const std::vector<std::string>& words, Io io) {
    const Args args = parseArgs(words, {"--board", "--square", "-o"});
    if (args.help) {
        io.out << kCalibrateUsage;
        return kExitOk;
    }
    const ChessboardSpec board = parseBoard(args);
    const std::string output = args.require("-o");
    if (args.positional.empty())
        throw UsageError("give the chessboard IMAGEs");

    std::vector<std::vector<cv::Point2f>> views;
    cv::Size size;
    for (const std::string& path : args.positional) {
        const cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
        if (gray.empty()) {
            io.err << path << ": cannot read image (missing, unreadable or not an image)\n";
            return kExitBadInput;
        }
        if (size.area() == 0)
            size = gray.size();
        if (gray.size() != size) {
            io.err << path << ": image is " << gray.cols << "x" << gray.rows << ", the first was "
                   << size.width << "x" << size.height
                   << "; all views must share one camera mode\n";
            return kExitBadInput;
        }
        if (auto corners = findChessboard(gray, board))
            views.push_back(std::move(*corners));
        else
            io.err << path << ": no " << board.cols << "x" << board.rows
                   << " chessboard found, view skipped\n";
    }
    if (views.size() < 3) {
        io.err << "waymark-cli calibrate: " << views.size()
               << " views show the board; at least 3 are needed\n";
        return kExitBadInput;
    }
    const CalibrationResult r = calibrateFromViews(views, size, board);
    writeFileAtomic(output, cameraYaml(r));
    io.err << "calibrated from " << r.views << " views: fx " << r.camera.fx << " fy " << r.camera.fy
           << " cx " << r.camera.cx << " cy " << r.camera.cy << ", RMS " << r.rms_px
           << " px; wrote " << output << '\n';
    return kExitOk;
}

} // namespace waymark::cli
