#pragma once
// Test helper: a Data Matrix symbol built from data codewords chosen by hand (ISO/IEC 16022
// Reed-Solomon and Annex F module placement), for streams no encoder at hand writes (ECIs).

#include "markers/code_encoder.hpp"

#include <cstdint>
#include <vector>

namespace waymark::testing {

// Returns the square single-region symbol of `size` modules (10 ... 26) holding `data`: pads
// (ISO/IEC 16022 §5.2.3) and error codewords added, finder pattern drawn. Throws
// std::invalid_argument when the size is not one of those or the data does not fit.
CodeModules symbolFromCodewords(const std::vector<std::uint8_t>& data, int size);

} // namespace waymark::testing
