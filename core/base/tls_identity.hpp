#pragma once

#include <string>

namespace waymark {

// A robot's TLS identity as the daemon serves it: its certificate and private key (PEM), the
// key's algorithm and the certificate's fingerprint, the one clients pin (docs/protocol.md §4.7).
struct TlsIdentity {
    std::string certificate_pem;
    std::string key_pem;
    std::string key_algorithm; // "rsa" or "ec"
    std::string fingerprint;   // certificateFingerprint() of the certificate
};

// Reads a PEM certificate and its unencrypted PEM private key. Throws InputError naming the file
// when one cannot be read, is not PEM of that kind, has an unsupported key type, or when the key
// does not belong to the certificate.
TlsIdentity loadTlsIdentity(const std::string& certificatePath, const std::string& keyPath);

// Returns the SHA-256 of a certificate's DER bytes as 32 uppercase hex pairs joined by colons,
// as `openssl x509 -noout -fingerprint -sha256` prints it, so a person can compare the two.
std::string certificateFingerprint(const std::string& der);

} // namespace waymark
