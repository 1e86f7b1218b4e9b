#pragma once
// The text of a Data Matrix (ECC 200) symbol from its error-corrected data codewords
// (ISO/IEC 16022 §5.2 encodation schemes, §5.4 ECI). libdmtx decodes the schemes too, but it
// writes an ECI's designator into the text as a control byte (a wrong label); this decoder knows
// ECIs and says which one the symbol used.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace waymark {

// What a symbol's data codewords say.
struct CodeText {
    // Without an ECI: the decoded bytes as they are (ISO 8859-1 by the standard's default), the
    // same bytes libdmtx gives. With one: UTF-8, every segment converted from its ECI's
    // character set (the part before the first ECI from ISO 8859-1).
    std::string text;
    int eci = -1;            // the first ECI designator in the symbol (-1: none)
    bool gs1 = false;        // FNC1 in first position: GS1 data (the FNC1 is not in `text`)
    bool structured = false; // a structured-append header (one symbol of several) was skipped
    std::string error;       // why the codewords are not a valid data stream (empty: valid)
};

// Decodes data codewords (pads included, error codewords excluded). Never throws: an invalid
// stream (a codeword no scheme allows, a Base 256 field past the end, an ECI whose character
// set is unknown) gives `error` and an empty `text`.
CodeText decodeCodeText(const std::vector<std::uint8_t>& data);

// Returns the character set name iconv knows for an ECI designator, or nothing (AIM ECI
// register: 3 ISO 8859-1, 7 ISO 8859-5, 26 UTF-8, ...).
std::optional<std::string> eciCharset(int eci);

} // namespace waymark
