#pragma once

#include <optional>
#include <string>
#include <vector>

namespace waymark::protocol {

// Robots whose TLS certificate a client has trusted, like SSH's known_hosts: one line per robot,
// "HOST:PORT FINGERPRINT", '#' starts a comment (docs/protocol.md §4.7).
struct KnownRobot {
    std::string address;     // "HOST:PORT" as the user typed it
    std::string fingerprint; // normalized (see normalizeFingerprint)
};

// What a certificate's fingerprint says about a robot in the list.
enum class PinCheck {
    Unknown, // no line for the address: ask the user (trust on first use)
    Trusted, // the line's fingerprint matches
    Changed  // the line holds another fingerprint: refuse, a robot was re-keyed or impersonated
};

// Returns `text` as 32 uppercase hex pairs joined by colons; accepts any case, with or without
// colons, and an optional "SHA256:" prefix. Throws InputError (source "fingerprint") otherwise.
std::string normalizeFingerprint(const std::string& text);

// Parses the list's text; `source` names it in messages. Throws InputError with the line number
// of a line that is not "HOST:PORT FINGERPRINT".
std::vector<KnownRobot> parseKnownRobots(const std::string& text, const std::string& source);

// Returns the list's text, one line per robot (what parseKnownRobots reads back).
std::string formatKnownRobots(const std::vector<KnownRobot>& robots);

// Reads the list; a missing file is an empty list. Throws InputError with the line number of a
// line that is not "HOST:PORT FINGERPRINT".
std::vector<KnownRobot> readKnownRobots(const std::string& path);

// Checks `fingerprint` for `address`; on Changed, `expected` (if given) gets the stored one.
PinCheck checkPin(const std::vector<KnownRobot>& robots, const std::string& address,
                  const std::string& fingerprint, std::string* expected = nullptr);

// Adds or replaces the line of `address` in the file (created with its directory; written to a
// temporary and renamed, so a crash leaves the old list). Throws on a write error.
void rememberRobot(const std::string& path, const std::string& address,
                   const std::string& fingerprint);

// The list's default place: $WAYMARK_KNOWN_ROBOTS, else $XDG_CONFIG_HOME/waymark/known_robots,
// else $HOME/.config/waymark/known_robots.
std::string defaultKnownRobotsPath();

} // namespace waymark::protocol
