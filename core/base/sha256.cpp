#include "base/sha256.hpp"

#include <openssl/crypto.h>
#include <openssl/evp.h>

#include <array>
#include <stdexcept>

namespace waymark {

namespace {

using Digest = std::array<unsigned char, EVP_MAX_MD_SIZE>;

// Fills `digest` with the SHA-256 of `bytes`; returns its size (32).
unsigned int sha256(const std::string& bytes, Digest& digest) {
    unsigned int size = 0;
    if (EVP_Digest(bytes.data(), bytes.size(), digest.data(), &size, EVP_sha256(), nullptr) != 1)
        throw std::runtime_error("sha256: OpenSSL digest failed");
    return size;
}

} // namespace

bool secretsEqual(const std::string& a, const std::string& b) {
    Digest da{}, db{};
    const unsigned int n = sha256(a, da);
    sha256(b, db);
    return CRYPTO_memcmp(da.data(), db.data(), n) == 0;
}

std::string sha256Hex(const std::string& bytes) {
    Digest digest{};
    const unsigned int size = sha256(bytes, digest);
    static constexpr char hex[] = "0123456789abcdef";
    std::string out;
    out.reserve(2 * size);
    for (unsigned i = 0; i < size; ++i) {
        out.push_back(hex[digest[i] >> 4]);
        out.push_back(hex[digest[i] & 0xf]);
    }
    return out;
}

} // namespace waymark
