#pragma once

#include <string>

namespace waymark {

// Returns the SHA-256 digest of `bytes` as 64 lowercase hex digits.
std::string sha256Hex(const std::string& bytes);

} // namespace waymark
