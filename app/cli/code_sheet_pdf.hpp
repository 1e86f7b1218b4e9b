#pragma once

#include "code_sheet.hpp"

#include <string>

namespace waymark::cli {

// Writes `sheet` as a PDF to `output` (whole or not at all), `creator` in its metadata; throws
// std::runtime_error when the file cannot be written.
void writeCodeSheetPdf(const widgets::CodeSheet& sheet, const std::string& output,
                       const std::string& creator);

} // namespace waymark::cli
