// The robot's TLS identity (certificate, key, fingerprint) and the client's list of known
// robots, pinned like SSH's known_hosts (docs/protocol.md §4.7).
#include "base/input_error.hpp"
#include "base/tls_identity.hpp"
#include "protocol/known_robots.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace waymark;
using namespace waymark::protocol;
namespace fs = std::filesystem;

namespace {

const std::string kTls = WAYMARK_TEST_DATA_DIR "/tls/";
// `openssl x509 -noout -fingerprint -sha256 -in tests/data/tls/robot.crt`
const std::string kRobotFingerprint = "38:BA:6F:3C:6A:C9:F9:E5:14:84:EF:15:9A:E3:19:1B:F7:6A:2F:"
                                      "A6:98:63:EB:E8:6A:79:5C:6D:12:9A:C6:D8";

std::string readAll(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Returns the InputError's what() that `f` throws, or "" when it throws nothing.
template <typename F> std::string inputError(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

class KnownRobotsTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ =
            fs::temp_directory_path() / ("waymark-known-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

} // namespace

TEST(TlsIdentity, FingerprintIsTheSha256OfTheDerBytesAsOpensslPrintsIt) {
    // SHA-256 of no bytes: e3b0c442 98fc1c14 ... 7852b855.
    const std::string fp = certificateFingerprint("");
    EXPECT_EQ(fp.substr(0, 12), "E3:B0:C4:42:");
    EXPECT_EQ(fp.substr(fp.size() - 11), "78:52:B8:55");
    EXPECT_EQ(fp.size(), 32u * 3 - 1);
}

TEST(TlsIdentity, ReadsTheCertificateAndKeyAndGivesOpensslsFingerprint) {
    const TlsIdentity id = loadTlsIdentity(kTls + "robot.crt", kTls + "robot.key");
    EXPECT_EQ(id.fingerprint, kRobotFingerprint);
    EXPECT_EQ(id.key_algorithm, "ec");
    EXPECT_NE(id.certificate_pem.find("BEGIN CERTIFICATE"), std::string::npos);
    EXPECT_NE(id.key_pem.find("PRIVATE KEY"), std::string::npos);
}

TEST(TlsIdentity, RefusesAKeyOfAnotherCertificateAndFilesOfTheWrongKind) {
    EXPECT_NE(inputError([] {
                  loadTlsIdentity(kTls + "robot.crt", kTls + "other.key");
              }).find("this key does not belong to the certificate"),
              std::string::npos);
    EXPECT_NE(inputError([] {
                  loadTlsIdentity(kTls + "robot.key", kTls + "robot.key");
              }).find("robot.key: not a PEM certificate"),
              std::string::npos);
    EXPECT_NE(inputError([] {
                  loadTlsIdentity(kTls + "robot.crt", kTls + "robot.crt");
              }).find("robot.crt: not an unencrypted PEM private key"),
              std::string::npos);
    EXPECT_NE(inputError([] {
                  loadTlsIdentity(kTls + "missing.crt", kTls + "robot.key");
              }).find("missing.crt: cannot read the file"),
              std::string::npos);
}

TEST(KnownRobots, FingerprintsAreNormalizedWhateverTheirSpelling) {
    const std::string plain = "38ba6f3c6ac9f9e51484ef159ae3191bf76a2fa69863ebe86a795c6d129ac6d8";
    EXPECT_EQ(normalizeFingerprint(plain), kRobotFingerprint);
    EXPECT_EQ(normalizeFingerprint("SHA256:" + plain), kRobotFingerprint);
    EXPECT_EQ(normalizeFingerprint(kRobotFingerprint), kRobotFingerprint);
    EXPECT_NE(inputError([] { normalizeFingerprint("38:BA"); }).find("got 4 in"),
              std::string::npos);
    EXPECT_NE(inputError([&] {
                  normalizeFingerprint(plain.substr(1) + "x");
              }).find("expected 64 hex digits"),
              std::string::npos);
}

TEST_F(KnownRobotsTest, AnUnknownRobotIsRememberedThenTrustedAndAChangedOneIsCaught) {
    const std::string list = (dir_ / "sub" / "known_robots").string();
    EXPECT_TRUE(readKnownRobots(list).empty()); // no file yet: nobody known
    EXPECT_EQ(checkPin(readKnownRobots(list), "robot:7600", kRobotFingerprint), PinCheck::Unknown);

    rememberRobot(list, "robot:7600", kRobotFingerprint);
    EXPECT_EQ(checkPin(readKnownRobots(list), "robot:7600", kRobotFingerprint), PinCheck::Trusted);
    // The same robot on another port is another entry.
    EXPECT_EQ(checkPin(readKnownRobots(list), "robot:7601", kRobotFingerprint), PinCheck::Unknown);

    const std::string other = std::string(kRobotFingerprint).replace(0, 2, "00");
    std::string expected;
    EXPECT_EQ(checkPin(readKnownRobots(list), "robot:7600", other, &expected), PinCheck::Changed);
    EXPECT_EQ(expected, kRobotFingerprint);

    // Re-keying replaces the line; other robots and comments stay.
    rememberRobot(list, "other:7600", kRobotFingerprint);
    rememberRobot(list, "robot:7600", other);
    const auto robots = readKnownRobots(list);
    ASSERT_EQ(robots.size(), 2u);
    EXPECT_EQ(checkPin(robots, "robot:7600", other), PinCheck::Trusted);
    EXPECT_EQ(checkPin(robots, "other:7600", kRobotFingerprint), PinCheck::Trusted);
    EXPECT_EQ(readAll(list).rfind("# Robots whose TLS certificate was trusted", 0), 0u);
}

TEST_F(KnownRobotsTest, AMalformedLineIsNamedByItsNumber) {
    const fs::path list = dir_ / "known_robots";
    std::ofstream(list) << "# comment\n\nrobot:7600 " << kRobotFingerprint << "\nrobot:7601\n";
    EXPECT_NE(inputError([&] {
                  readKnownRobots(list.string());
              }).find("known_robots: 4: expected \"HOST:PORT FINGERPRINT\""),
              std::string::npos)
        << inputError([&] { readKnownRobots(list.string()); });
    std::ofstream(list) << "robot:7600 zz\n";
    EXPECT_NE(inputError([&] { readKnownRobots(list.string()); }).find(": 1: expected 64 hex"),
              std::string::npos)
        << inputError([&] { readKnownRobots(list.string()); });
}
