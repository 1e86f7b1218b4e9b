#pragma once

// The payloads of event.learn, one type per state that carries fields (docs/protocol.md). The
// robot builds its learn events from these and clients read them back with the same code, so
// the fields of a state are written in one place. LearnEvent stays the wire container: a
// client keeps ignoring states it does not know.

#include "protocol/messages.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace waymark::protocol {

// States without fields.
inline constexpr std::string_view kLearnTourDone = "tour-done"; // lights: tour driven
inline constexpr std::string_view kLearnExplorationLimit = "exploration-limit"; // topo: stopped far
inline constexpr std::string_view kLearnExplored = "explored"; // explored all there is

// "light": a light passed while a lights map is learned, under its id in the map being built.
struct LearnedLight {
    static constexpr std::string_view kState = "light";
    std::string id;
    double t = 0.0;          // s, robot clock
    double x = 0.0, y = 0.0; // m, odometry frame of the map being learned
    std::optional<std::string> crossing;
    bool operator==(const LearnedLight&) const = default;
};

// "junction": the topological explorer arrived at a junction.
struct LearnedJunction {
    static constexpr std::string_view kState = "junction";
    std::int64_t junction = 0; // 1-based count of arrivals
    std::string corridor;      // the corridor type arrived at, "Y0".."Y7" ("type" is the wire's)
    std::string action;        // turn action name
    std::int64_t nodes = 0;
    std::int64_t loop_closures = 0;
    bool operator==(const LearnedJunction&) const = default;
};

// "explored" from the markers modality's automatic learning: what the map holds, and why it
// stopped early when a limit or a fault ended it.
struct MarkersExplored {
    static constexpr std::string_view kState = kLearnExplored;
    std::int64_t observation_points = 0;
    std::int64_t global_maps = 0;
    std::int64_t codes = 0;
    std::optional<std::string> stopped;
    bool operator==(const MarkersExplored&) const = default;
};

// Returns the event.learn of a state without fields.
LearnEvent learnEvent(std::string_view state);
// Returns the event.learn carrying `payload`.
LearnEvent learnEvent(const LearnedLight& payload);
LearnEvent learnEvent(const LearnedJunction& payload);
LearnEvent learnEvent(const MarkersExplored& payload);
// Returns the event.learn "observation-point" of a finished sweep (its learn.mark reply).
LearnEvent learnEvent(const LearnMarkReply& point);

// Each returns the payload when `e` has that state (and, for MarkersExplored, its counts),
// nothing for another state; throws InputError naming the field when the state matches but a
// field is missing or of the wrong type.
std::optional<LearnedLight> learnedLight(const LearnEvent& e);
std::optional<LearnedJunction> learnedJunction(const LearnEvent& e);
std::optional<MarkersExplored> markersExplored(const LearnEvent& e);
std::optional<LearnMarkReply> learnedObservationPoint(const LearnEvent& e);

} // namespace waymark::protocol
