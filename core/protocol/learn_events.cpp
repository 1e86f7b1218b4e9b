#include "protocol/learn_events.hpp"

#include "base/json_fields.hpp"

namespace waymark::protocol {

namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kObservationPoint = "observation-point";

// The cursor over `e`'s fields, named for error messages as "event.learn <state>".
JsonCursor fieldsOf(const LearnEvent& e) {
    return JsonCursor(e.details, "event.learn " + e.state);
}

} // namespace

LearnEvent learnEvent(std::string_view state) {
    return LearnEvent{std::string(state), Json::object()};
}

LearnEvent learnEvent(const LearnedLight& p) {
    Json f{{"id", p.id}, {"t", p.t}, {"x", p.x}, {"y", p.y}};
    if (p.crossing)
        f["crossing"] = *p.crossing;
    return LearnEvent{std::string(LearnedLight::kState), std::move(f)};
}

LearnEvent learnEvent(const LearnedJunction& p) {
    return LearnEvent{std::string(LearnedJunction::kState),
                      Json{{"junction", p.junction},
                           {"corridor", p.corridor},
                           {"action", p.action},
                           {"nodes", p.nodes},
                           {"loop_closures", p.loop_closures}}};
}

LearnEvent learnEvent(const MarkersExplored& p) {
    Json f{{"observation_points", p.observation_points},
           {"global_maps", p.global_maps},
           {"codes", p.codes}};
    if (p.stopped)
        f["stopped"] = *p.stopped;
    return LearnEvent{std::string(MarkersExplored::kState), std::move(f)};
}

LearnEvent learnEvent(const LearnMarkReply& point) {
    return LearnEvent{std::string(kObservationPoint), toFields(point)};
}

std::optional<LearnedLight> learnedLight(const LearnEvent& e) {
    if (e.state != LearnedLight::kState)
        return std::nullopt;
    const JsonCursor c = fieldsOf(e);
    c.expectObject();
    LearnedLight p;
    p.id = c.requireNonEmptyString("id");
    p.t = c.requireNumber("t");
    p.x = c.requireNumber("x");
    p.y = c.requireNumber("y");
    if (c.has("crossing"))
        p.crossing = c.requireString("crossing");
    return p;
}

std::optional<LearnedJunction> learnedJunction(const LearnEvent& e) {
    if (e.state != LearnedJunction::kState)
        return std::nullopt;
    const JsonCursor c = fieldsOf(e);
    c.expectObject();
    LearnedJunction p;
    p.junction = c.requireInteger("junction");
    p.corridor = c.requireString("corridor");
    p.action = c.requireString("action");
    p.nodes = c.requireInteger("nodes");
    p.loop_closures = c.requireInteger("loop_closures");
    return p;
}

std::optional<MarkersExplored> markersExplored(const LearnEvent& e) {
    // The topological explorer's "explored" has no counts: not this payload.
    if (e.state != MarkersExplored::kState || !e.details.is_object() ||
        !e.details.contains("codes"))
        return std::nullopt;
    const JsonCursor c = fieldsOf(e);
    MarkersExplored p;
    p.observation_points = c.requireInteger("observation_points");
    p.global_maps = c.requireInteger("global_maps");
    p.codes = c.requireInteger("codes");
    if (c.has("stopped"))
        p.stopped = c.requireString("stopped");
    return p;
}

std::optional<LearnMarkReply> learnedObservationPoint(const LearnEvent& e) {
    if (e.state != kObservationPoint)
        return std::nullopt;
    return parseLearnMarkReply(e.details);
}

} // namespace waymark::protocol
