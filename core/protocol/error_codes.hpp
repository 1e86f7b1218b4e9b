#pragma once

#include <array>
#include <string_view>

// Every error code of the robot protocol (DESIGN.md §4, docs/protocol.md), in one place.
namespace waymark::protocol::errc {

// --- Transport and message shape.
inline constexpr std::string_view kBadJson = "bad-json";              // not JSON, or not an object
inline constexpr std::string_view kBadRequest = "bad-request";        // bad envelope or field
inline constexpr std::string_view kUnknownType = "unknown-type";      // no such request type
inline constexpr std::string_view kFrameTooLarge = "frame-too-large"; // length > 16 MiB
inline constexpr std::string_view kBadFrame = "bad-frame";            // length 0 or not UTF-8

// --- Session.
inline constexpr std::string_view kNotHello = "not-hello";               // request before hello
inline constexpr std::string_view kProtocolVersion = "protocol-version"; // unsupported version
inline constexpr std::string_view kUnauthorized = "unauthorized";        // wrong or missing token
inline constexpr std::string_view kBusy = "busy";                       // a controller is connected
inline constexpr std::string_view kForbidden = "forbidden";             // command from an observer
inline constexpr std::string_view kTooManyClients = "too-many-clients"; // connection limit
inline constexpr std::string_view kHelloTimeout = "hello-timeout";      // no hello in time
inline constexpr std::string_view kTlsRequired = "tls-required";        // plain client, TLS port

// --- Commands.
inline constexpr std::string_view kBadState = "bad-state";             // not allowed in this state
inline constexpr std::string_view kNoMap = "no-map";                   // no robot map learnt yet
inline constexpr std::string_view kChecksum = "checksum";              // sha256 does not match
inline constexpr std::string_view kBadMission = "bad-mission";         // mission fails its schema
inline constexpr std::string_view kMapMismatch = "map-mismatch";       // mission for another map
inline constexpr std::string_view kUnknownMission = "unknown-mission"; // no such mission_id
inline constexpr std::string_view kNotAtStart = "not-at-start";        // pose > 1 m from start
inline constexpr std::string_view kNotSimulated = "not-simulated";     // learn.tour on a real robot
inline constexpr std::string_view kLearningFailed = "learning-failed"; // learn.stop: no usable map
inline constexpr std::string_view kUnsupported = "unsupported"; // the robot lacks what it needs

// All codes above, for checks and documentation tests.
inline constexpr std::array<std::string_view, 23> kAll = {
    kBadJson,         kBadRequest,   kUnknownType,  kFrameTooLarge,  kBadFrame,       kNotHello,
    kProtocolVersion, kUnauthorized, kBusy,         kForbidden,      kTooManyClients, kHelloTimeout,
    kTlsRequired,     kBadState,     kNoMap,        kChecksum,       kBadMission,     kMapMismatch,
    kUnknownMission,  kNotAtStart,   kNotSimulated, kLearningFailed, kUnsupported};

} // namespace waymark::protocol::errc
