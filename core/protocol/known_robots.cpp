#include "protocol/known_robots.hpp"

#include "base/input_error.hpp"
#include "base/json_file.hpp"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace waymark::protocol {

std::string normalizeFingerprint(const std::string& text) {
    std::string s = text;
    if (s.size() > 7 && (s.compare(0, 7, "SHA256:") == 0 || s.compare(0, 7, "sha256:") == 0))
        s = s.substr(7);
    std::string hex;
    for (const char c : s) {
        if (c == ':')
            continue;
        if (!std::isxdigit(static_cast<unsigned char>(c)))
            throw InputError("fingerprint", "",
                             "expected 64 hex digits (pairs may be joined by ':'), got \"" + text +
                                 "\"");
        hex.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
    }
    if (hex.size() != 64)
        throw InputError("fingerprint", "",
                         "expected 64 hex digits (a SHA-256), got " + std::to_string(hex.size()) +
                             " in \"" + text + "\"");
    std::string out;
    for (size_t i = 0; i < hex.size(); i += 2) {
        if (i)
            out.push_back(':');
        out.append(hex, i, 2);
    }
    return out;
}

std::vector<KnownRobot> parseKnownRobots(const std::string& text, const std::string& source) {
    std::vector<KnownRobot> robots;
    std::istringstream in(text);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (const auto hash = line.find('#'); hash != std::string::npos)
            line.erase(hash);
        std::istringstream fields(line);
        std::string address, fingerprint, extra;
        if (!(fields >> address))
            continue; // blank or comment
        if (!(fields >> fingerprint) || (fields >> extra) || address.rfind(':') == 0 ||
            address.rfind(':') == std::string::npos)
            throw InputError(source, "", "expected \"HOST:PORT FINGERPRINT\"", number);
        try {
            robots.push_back({address, normalizeFingerprint(fingerprint)});
        } catch (const InputError& e) {
            throw InputError(source, "", e.problem(), number);
        }
    }
    return robots;
}

std::string formatKnownRobots(const std::vector<KnownRobot>& robots) {
    std::string out;
    for (const KnownRobot& r : robots)
        out += r.address + " " + r.fingerprint + "\n";
    return out;
}

std::vector<KnownRobot> readKnownRobots(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (std::filesystem::exists(path))
            throw InputError(path, "", "cannot read the file");
        return {};
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseKnownRobots(text.str(), path);
}

PinCheck checkPin(const std::vector<KnownRobot>& robots, const std::string& address,
                  const std::string& fingerprint, std::string* expected) {
    const std::string wanted = normalizeFingerprint(fingerprint);
    bool listed = false;
    for (const KnownRobot& r : robots) {
        if (r.address != address)
            continue;
        if (r.fingerprint == wanted)
            return PinCheck::Trusted;
        listed = true;
        if (expected)
            *expected = r.fingerprint;
    }
    return listed ? PinCheck::Changed : PinCheck::Unknown;
}

void rememberRobot(const std::string& path, const std::string& address,
                   const std::string& fingerprint) {
    const std::string pin = normalizeFingerprint(fingerprint);
    std::string kept;
    bool replaced = false;
    if (std::ifstream in(path); in) {
        std::string line;
        while (std::getline(in, line)) {
            std::istringstream fields(line);
            std::string first;
            if (fields >> first && first == address) {
                if (!replaced)
                    kept += address + " " + pin + "\n";
                replaced = true;
                continue;
            }
            kept += line + "\n";
        }
    } else {
        kept = "# Robots whose TLS certificate was trusted: HOST:PORT SHA-256 fingerprint\n";
    }
    if (!replaced)
        kept += address + " " + pin + "\n";
    const std::filesystem::path p(path);
    if (p.has_parent_path())
        std::filesystem::create_directories(p.parent_path());
    writeFileAtomic(path, kept);
}

std::string defaultKnownRobotsPath() {
    if (const char* v = std::getenv("WAYMARK_KNOWN_ROBOTS"); v && *v)
        return v;
    if (const char* v = std::getenv("XDG_CONFIG_HOME"); v && *v)
        return std::string(v) + "/waymark/known_robots";
    const char* home = std::getenv("HOME");
    return std::string(home && *home ? home : ".") + "/.config/waymark/known_robots";
}

} // namespace waymark::protocol
