#include "sim/topo_scenario.hpp"

#include "sim/corridor_graph.hpp"

#include <limits>
#include <set>

namespace waymark {
namespace {

std::string node(const JsonCursor& c, const World& world, std::string_view key) {
    const std::string name = c.requireNonEmptyString(key);
    if (world.nodes.count(name) == 0)
        c.failAt(key, "unknown node \"" + name + "\"");
    return name;
}

TopoStart start(const JsonCursor& c, const World& world, std::string_view startKey,
                std::string_view towardKey) {
    TopoStart s;
    s.start = node(c, world, startKey);
    s.toward = node(c, world, towardKey);
    if (edgeLength(world, s.start, s.toward) < 0)
        c.failAt(towardKey, "no corridor joins \"" + s.start + "\" and \"" + s.toward + "\"");
    return s;
}

} // namespace

TopoSpec parseTopoSpec(const JsonCursor& root, const World& world) {
    TopoSpec spec;
    if (const auto r = root.optionalObject("robot")) {
        if (const auto d = r->optionalObject("depth")) {
            d->rejectUnknownKeys({"width", "height", "hfov_deg", "vfov_deg", "min_range",
                                  "max_range", "height_m", "noise_base", "noise_quad",
                                  "grazing_deg", "edge_gap_px", "dropout", "noise"});
            DepthCameraSpec& c = spec.depth;
            // Bounded so that an unchecked cast cannot wrap a huge value into a valid one.
            c.width = d->optionalIntegerIn("width", c.width, 0, 65536);
            c.height = d->optionalIntegerIn("height", c.height, 0, 65536);
            c.hfov_deg = d->optionalPositive("hfov_deg", c.hfov_deg);
            c.vfov_deg = d->optionalPositive("vfov_deg", c.vfov_deg);
            c.min_range = d->optionalPositive("min_range", c.min_range);
            c.max_range = d->optionalPositive("max_range", c.max_range);
            c.height_m = d->optionalPositive("height_m", c.height_m);
            c.noise_base = d->optionalNonNegative("noise_base", c.noise_base);
            c.noise_quad = d->optionalNonNegative("noise_quad", c.noise_quad);
            c.grazing_deg = d->optionalPositive("grazing_deg", c.grazing_deg);
            c.edge_gap_px = d->optionalIntegerIn("edge_gap_px", c.edge_gap_px, 0, 65536);
            c.dropout = d->optionalNonNegative("dropout", c.dropout);
            c.noise = d->optionalBool("noise", c.noise);
            if (c.width < 16 || c.height < 16)
                d->fail("the depth image must be at least 16 x 16 pixels");
            if (c.max_range <= c.min_range)
                d->failAt("max_range", "must be more than min_range");
        }
    }
    const JsonCursor e = root.requireObject("explore");
    e.rejectUnknownKeys({"start", "toward", "max_distance_m", "policy", "fuse_lengths"});
    spec.explore = start(e, world, "start", "toward");
    spec.explore.name = "explore";
    spec.max_distance_m = e.optionalPositive("max_distance_m", spec.max_distance_m);
    spec.policy = e.optionalString("policy", spec.policy);
    if (spec.policy != "random")
        e.failAt("policy", "unknown policy \"" + spec.policy + "\" (expected: random)");
    spec.fuse_lengths = e.optionalBool("fuse_lengths", spec.fuse_lengths);

    std::set<std::string> names;
    if (const auto l = root.optionalArray("localize"))
        for (const JsonCursor& c : l->items()) {
            c.expectObject();
            c.rejectUnknownKeys({"name", "start", "toward"});
            TopoStart s = start(c, world, "start", "toward");
            s.name = c.requireNonEmptyString("name");
            if (!names.insert(s.name).second)
                c.failAt("name", "duplicate name \"" + s.name + "\"");
            spec.localize.push_back(s);
        }
    if (const auto t = root.optionalArray("tasks"))
        for (const JsonCursor& c : t->items()) {
            c.expectObject();
            c.rejectUnknownKeys({"name", "from", "to"});
            TopoTask task;
            task.name = c.requireNonEmptyString("name");
            if (!names.insert(task.name).second)
                c.failAt("name", "duplicate name \"" + task.name + "\"");
            const JsonCursor from = c.requireObject("from");
            from.rejectUnknownKeys({"node", "toward"});
            task.from = start(from, world, "node", "toward");
            const JsonCursor to = c.requireObject("to");
            to.rejectUnknownKeys({"node", "toward", "distance"});
            const TopoStart place = start(to, world, "node", "toward");
            task.to = place.start;
            task.to_toward = place.toward;
            task.distance = to.requireNonNegative("distance");
            const double len = edgeLength(world, task.to, task.to_toward);
            if (task.distance > len)
                to.failAt("distance", "the corridor " + task.to + "-" + task.to_toward + " is " +
                                          std::to_string(len) + " m long");
            spec.tasks.push_back(task);
        }
    return spec;
}

} // namespace waymark
