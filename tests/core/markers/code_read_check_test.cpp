#include "markers/code_encoder.hpp"
#include "markers/code_read_check.hpp"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

// A clean symbol of `label` at 8 px per module with a 2-module quiet zone, and the code as the
// detector would report it (corners on the symbol's outer edges, L corner first).
struct Rendered {
    cv::Mat image;
    DetectedCode code;
};

Rendered render(const std::string& label, int size = 10) {
    const CodeModules m = encodeDataMatrix(label, size);
    Rendered r;
    r.image = renderCodeModules(m, 8, 2);
    const double lo = 16 - 0.5, right = 16 + 8.0 * m.cols - 0.5, bottom = 16 + 8.0 * m.rows - 0.5;
    r.code.label = label;
    r.code.rows = m.rows;
    r.code.cols = m.cols;
    r.code.corners = {Eigen::Vector2d(lo, bottom), Eigen::Vector2d(right, bottom),
                      Eigen::Vector2d(right, lo), Eigen::Vector2d(lo, lo)};
    return r;
}

} // namespace

TEST(CodeReadCheck, ConfirmsATrueRead) {
    for (const std::string label : {"A06", "E07", "Z99"}) {
        const Rendered r = render(label);
        EXPECT_TRUE(confirmCodeRead(r.image, r.code)) << label;
    }
    const Rendered big = render("WAYMARK-0042", 16);
    EXPECT_TRUE(confirmCodeRead(big.image, big.code));
}

TEST(CodeReadCheck, RefusesAnotherLabelOnTheSameSymbol) {
    // The benchmark's one false read: "E07" reported where the frame held A06 and others.
    Rendered r = render("A06");
    r.code.label = "E07";
    EXPECT_FALSE(confirmCodeRead(r.image, r.code));
}

TEST(CodeReadCheck, RefusesAGridFittedOneModuleOff) {
    Rendered r = render("A06");
    for (auto& c : r.code.corners)
        c.x() += 8.0; // one module to the right: the L bar is sampled as data
    EXPECT_FALSE(confirmCodeRead(r.image, r.code));
    Rendered s = render("A06");
    s.code.rows = s.code.cols = 12; // the wrong symbol size
    EXPECT_FALSE(confirmCodeRead(s.image, s.code));
}

TEST(CodeReadCheck, RefusesASymbolLeavingTheImage) {
    Rendered r = render("A06");
    for (auto& c : r.code.corners)
        c.x() -= 40.0;
    EXPECT_FALSE(confirmCodeRead(r.image, r.code));
}
