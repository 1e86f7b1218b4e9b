#pragma once

#include <string>

namespace waymark {

// Returns the SHA-256 digest of `bytes` as 64 lowercase hex digits.
std::string sha256Hex(const std::string& bytes);

// Returns whether the secrets `a` and `b` are equal, in time that depends on neither: their
// SHA-256 digests are compared with OpenSSL's CRYPTO_memcmp, so neither a common prefix nor a
// length difference shows in the timing (a token check must not tell how much was right).
bool secretsEqual(const std::string& a, const std::string& b);

} // namespace waymark
