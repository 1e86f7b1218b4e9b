#include "topo/topo_map_io.hpp"

#include "base/json_fields.hpp"
#include "base/json_file.hpp"

#include <cmath>
#include <limits>

namespace waymark {
namespace {
constexpr const char* kFormat = "waymark-topo-map";
constexpr int kVersion = 1;
} // namespace

nlohmann::ordered_json topoMapToJson(const TopoMap& map, const std::string& mapId) {
    using Json = nlohmann::ordered_json;
    Json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["map_id"] = mapId;
    Json nodes = Json::array();
    for (size_t n = 0; n < map.nodes.size(); ++n) {
        const TopoNode& node = map.nodes[n];
        Json ports = Json::array();
        for (int b : node.ports)
            ports.push_back(b < 0 ? Json(nullptr) : Json(b));
        nodes.push_back({{"id", map.label(int(n))},
                         {"name", node.name},
                         {"type_from_d0", corridorTypeName(map.typeSeen(int(n), 0))},
                         {"ports", ports},
                         {"sketch", Json::array({node.sketch.x(), node.sketch.y()})}});
    }
    j["nodes"] = nodes;
    Json branches = Json::array();
    for (const TopoBranch& b : map.branches) {
        Json ends = Json::array();
        for (const BranchEnd& e : b.ends)
            ends.push_back(e.open() ? Json(nullptr) : Json{{"node", e.node}, {"port", e.port}});
        branches.push_back({{"ends", ends},
                            {"length", std::isnan(b.length) ? Json(nullptr) : Json(b.length)},
                            {"traversals", b.traversals}});
    }
    j["branches"] = branches;
    return j;
}

TopoMap parseTopoMap(const nlohmann::ordered_json& j, const std::string& source,
                     std::string& mapId) {
    checkFormat(j, source, kFormat, kVersion);
    const JsonCursor root(j, source);
    root.rejectUnknownKeys({"format", "version", "map_id", "nodes", "branches"});
    mapId = root.requireNonEmptyString("map_id");
    TopoMap map;
    const JsonCursor branches = root.requireArray("branches");
    const JsonCursor nodes = root.requireArray("nodes");
    for (const JsonCursor& n : nodes.items()) {
        n.expectObject();
        n.rejectUnknownKeys({"id", "name", "type_from_d0", "ports", "sketch"});
        TopoNode node;
        node.name = n.optionalString("name", "");
        const JsonCursor ports = n.requireArray("ports");
        if (ports.size() != 4)
            ports.fail("expected 4 ports (one per direction), got " + std::to_string(ports.size()));
        for (size_t d = 0; d < 4; ++d) {
            const JsonCursor p = ports.at(d);
            if (p.value().is_null())
                continue;
            const auto b = p.integer();
            if (b < 0 || size_t(b) >= branches.size())
                p.fail("branch " + std::to_string(b) + " does not exist (" +
                       std::to_string(branches.size()) + " branches)");
            node.ports[d] = int(b);
        }
        if (const auto s = n.optionalArray("sketch"); s && s->size() == 2)
            node.sketch = {s->at(0).number(), s->at(1).number()};
        map.nodes.push_back(node);
    }
    for (const JsonCursor& b : branches.items()) {
        b.expectObject();
        b.rejectUnknownKeys({"ends", "length", "traversals"});
        TopoBranch br;
        const JsonCursor ends = b.requireArray("ends");
        if (ends.size() != 2)
            ends.fail("expected 2 ends, got " + std::to_string(ends.size()));
        for (size_t k = 0; k < 2; ++k) {
            const JsonCursor e = ends.at(k);
            if (e.value().is_null())
                continue;
            e.expectObject();
            const auto node = e.requireInteger("node"), port = e.requireInteger("port");
            if (node < 0 || size_t(node) >= map.nodes.size())
                e.failAt("node", "node " + std::to_string(node) + " does not exist");
            if (port < 0 || port > 3)
                e.failAt("port", "a port is a direction 0..3, got " + std::to_string(port));
            const size_t bi = map.branches.size();
            if (map.nodes[size_t(node)].ports[size_t(port)] != int(bi))
                e.fail("node " + std::to_string(node) + " does not list this branch on port " +
                       std::to_string(port));
            br.ends[k] = {int(node), int(port)};
        }
        if (b.has("length") && !b.value()["length"].is_null())
            br.length = b.requirePositive("length");
        br.traversals = b.optionalIntegerIn("traversals", 0, 0, std::numeric_limits<int>::max());
        map.branches.push_back(br);
    }
    // Every port must be matched by its branch's end.
    for (size_t n = 0; n < map.nodes.size(); ++n)
        for (int d = 0; d < 4; ++d) {
            const int b = map.nodes[n].ports[size_t(d)];
            if (b < 0)
                continue;
            bool listed = false;
            for (const BranchEnd& e : map.branches[size_t(b)].ends)
                listed = listed || (e.node == int(n) && e.port == d);
            if (!listed)
                nodes.at(n).fail("port " + std::to_string(d) + " names branch " +
                                 std::to_string(b) + ", which does not end here");
        }

    return map;
}

} // namespace waymark
