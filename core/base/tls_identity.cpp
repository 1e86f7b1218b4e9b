#include "base/tls_identity.hpp"

#include "base/input_error.hpp"

#include <openssl/bio.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <fstream>
#include <memory>
#include <sstream>

namespace waymark {

namespace {

template <auto Free> struct Deleter {
    template <typename T> void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO_free>>;
using Cert = std::unique_ptr<X509, Deleter<X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY_free>>;

// Returns the whole file, or throws InputError naming it.
std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path, "", "cannot read the file");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

Bio memoryBio(const std::string& text) {
    return Bio(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
}

} // namespace

std::string certificateFingerprint(const std::string& der) {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int size = 0;
    if (EVP_Digest(der.data(), der.size(), digest, &size, EVP_sha256(), nullptr) != 1)
        throw std::runtime_error("certificateFingerprint: OpenSSL digest failed");
    static constexpr char hex[] = "0123456789ABCDEF";
    std::string out;
    for (unsigned i = 0; i < size; ++i) {
        if (i)
            out.push_back(':');
        out.push_back(hex[digest[i] >> 4]);
        out.push_back(hex[digest[i] & 0xf]);
    }
    return out;
}

TlsIdentity loadTlsIdentity(const std::string& certificatePath, const std::string& keyPath) {
    TlsIdentity id;
    id.certificate_pem = readText(certificatePath);
    id.key_pem = readText(keyPath);
    Bio certBio = memoryBio(id.certificate_pem);
    const Cert cert(PEM_read_bio_X509(certBio.get(), nullptr, nullptr, nullptr));
    if (!cert)
        throw InputError(certificatePath, "", "not a PEM certificate (BEGIN CERTIFICATE)");
    Bio keyBio = memoryBio(id.key_pem);
    // An empty passphrase callback: a key with a passphrase fails here instead of prompting.
    const Key key(PEM_read_bio_PrivateKey(
        keyBio.get(), nullptr, [](char*, int, int, void*) { return 0; }, nullptr));
    if (!key)
        throw InputError(keyPath, "",
                         "not an unencrypted PEM private key (a daemon cannot ask for a "
                         "passphrase)");
    switch (EVP_PKEY_base_id(key.get())) {
    case EVP_PKEY_RSA:
        id.key_algorithm = "rsa";
        break;
    case EVP_PKEY_EC:
        id.key_algorithm = "ec";
        break;
    default: // DSA and the rest: TLS 1.3 has no DSA, and Qt reads RSA and EC keys
        throw InputError(keyPath, "", "unsupported key type (use an RSA or EC key)");
    }
    if (X509_check_private_key(cert.get(), key.get()) != 1)
        throw InputError(keyPath, "",
                         "this key does not belong to the certificate " + certificatePath);
    unsigned char* der = nullptr;
    const int n = i2d_X509(cert.get(), &der);
    if (n <= 0)
        throw InputError(certificatePath, "", "cannot encode the certificate");
    id.fingerprint =
        certificateFingerprint(std::string(reinterpret_cast<char*>(der), static_cast<size_t>(n)));
    OPENSSL_free(der);
    return id;
}

} // namespace waymark
