#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace waymark {

// The module grid of one DataMatrix symbol, finder pattern included, as it is printed: row 0
// at the top, column 0 at the left (the solid bars run along the left column and bottom row).
struct CodeModules {
    int rows = 0, cols = 0;
    std::vector<std::uint8_t> dark; // rows * cols, row-major, 1 = dark module

    // Returns true when the module at (row, col) is dark.
    bool isDark(int row, int col) const { return dark[static_cast<size_t>(row * cols + col)] != 0; }
};

// Encodes `label` with libdmtx into a square symbol of `symbol_size` modules per side (10 for
// the paper's 10x10 codes; 0 picks the smallest square symbol that holds the label). Throws
// std::invalid_argument when the label is empty or does not fit the requested size.
CodeModules encodeDataMatrix(const std::string& label, int symbol_size = 10);

// Returns an 8-bit grey image of the symbol: `module_px` pixels per module (>= 1), dark modules
// 0 and light ones 255, with a light quiet zone of `quiet_modules` modules on every side.
cv::Mat renderCodeModules(const CodeModules& modules, int module_px, int quiet_modules = 1);

} // namespace waymark
