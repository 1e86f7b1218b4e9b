#include "project_file.hpp"

#include "base/input_error.hpp"
#include "base/json_fields.hpp"
#include "base/json_file.hpp"
#include "markers/marker_map_io.hpp"
#include "topo/topo_map_io.hpp"

#include <nlohmann/json.hpp>

namespace waymark::studio {

using nlohmann::ordered_json;

namespace {

ordered_json vec(const Eigen::Vector2d& v) {
    return ordered_json::array({v.x(), v.y()});
}

Eigen::Vector2d readVec(const JsonCursor& c) {
    c.expectArray();
    if (c.size() != 2)
        c.fail("expected two numbers");
    return {c.at(0).number(), c.at(1).number()};
}

// Runs `parse` on an embedded object, so that its messages carry the pointer from the file's top.
template <class F> auto embedded(const std::string& source, const std::string& prefix, F&& parse) {
    try {
        return parse();
    } catch (const InputError& e) {
        throw InputError(source, prefix + e.pointer(), e.problem(), e.line(), e.column());
    }
}

} // namespace

std::string projectToJsonText(const ProjectData& p) {
    ordered_json j;
    j["format"] = "waymark-project";
    j["version"] = kProjectVersion;
    j["robot_map"] = p.robot ? robotMapToJson(*p.robot) : ordered_json(nullptr);
    j["user_map"] = p.user ? userMapToJson(*p.user) : ordered_json(nullptr);
    ordered_json pairs = ordered_json::array();
    for (const auto& pair : p.loop_pairs)
        pairs.push_back({pair.first, pair.second});
    j["loop_pairs"] = pairs;
    ordered_json routes = ordered_json::array();
    for (const auto& r : p.routes)
        routes.push_back(routeToJson(r));
    j["routes"] = routes;
    j["current_route"] = p.current_route;
    ordered_json view;
    view["centre"] = vec(p.view.centre);
    view["half_size"] = vec(p.view.half_size);
    view["anchor_instance"] =
        p.view.anchor_instance ? ordered_json(*p.view.anchor_instance) : ordered_json(nullptr);
    j["local_view"] = view;
    if (p.marker_map) // optional: a lights-only project's file stays as it was
        j["marker_map"] = markerMapToJson(*p.marker_map);
    if (p.topo_map) { // optional, like the marker map
        j["topo_map"] = topoMapToJson(p.topo_map->map, p.topo_map->map_id);
        j["topo_robot_labels"] = p.topo_map->robot_labels;
    }
    if (!p.robots.empty()) {
        auto& robots = j["robots"] = ordered_json::array();
        for (const auto& r : p.robots)
            robots.push_back(
                {{"name", r.name}, {"host", r.host}, {"port", r.port}, {"tls", r.tls}});
    }
    return j.dump(2) + "\n";
}

ProjectData parseProject(const std::string& text, const std::string& source) {
    const ordered_json j = parseOrderedJsonText(text, source);
    checkFormat(j, source, "waymark-project", kProjectVersion);
    const JsonCursor root(j, source);
    root.rejectUnknownKeys({"format", "version", "robot_map", "user_map", "loop_pairs", "routes",
                            "current_route", "local_view", "marker_map", "topo_map",
                            "topo_robot_labels", "robots"});
    ProjectData p;
    if (root.has("robot_map") && !j.at("robot_map").is_null())
        p.robot = embedded(source, "/robot_map",
                           [&] { return parseRobotMap(j.at("robot_map"), source); });
    if (root.has("user_map") && !j.at("user_map").is_null()) {
        if (!p.robot)
            root.failAt("user_map", "a user map needs the robot map it was made from");
        p.user =
            embedded(source, "/user_map", [&] { return parseUserMap(j.at("user_map"), source); });
        if (p.user->robot_map_id != p.robot->map_id)
            root.child("user_map").failAt("robot_map_id", "does not match the robot map's map_id");
    }
    if (auto pairs = root.optionalArray("loop_pairs")) {
        for (const auto& item : pairs->items()) {
            item.expectArray();
            if (item.size() != 2)
                item.fail("expected two robot-map light ids");
            CyclePair pair{item.at(0).string(), item.at(1).string()};
            for (size_t k = 0; k < 2; ++k) {
                const std::string& id = k == 0 ? pair.first : pair.second;
                if (!p.robot || !p.robot->findLight(id))
                    item.at(k).fail("no light '" + id + "' in the robot map");
            }
            p.loop_pairs.push_back(pair);
        }
    }
    if (auto routes = root.optionalArray("routes")) {
        for (const auto& item : routes->items()) {
            Route r =
                embedded(source, item.pointer(), [&] { return parseRoute(item.value(), source); });
            for (size_t w = 0; w < r.waypoints.size(); ++w) {
                const auto& wp = r.waypoints[w];
                const std::string at = "/waypoints/" + std::to_string(w);
                if (p.user && !p.user->findLight(wp.light))
                    throw InputError(source, item.pointer() + at + "/light",
                                     "no light '" + wp.light + "' in the user map");
            }
            p.routes.push_back(std::move(r));
        }
    }
    if (root.has("current_route")) {
        const auto k = root.child("current_route").integer();
        if (k < 0 || (k >= static_cast<std::int64_t>(p.routes.size()) && k != 0))
            root.failAt("current_route", "no such route");
        p.current_route = static_cast<int>(k);
    }
    if (auto view = root.optionalObject("local_view")) {
        view->rejectUnknownKeys({"centre", "half_size", "anchor_instance"});
        p.view.centre = readVec(view->child("centre"));
        p.view.half_size = readVec(view->child("half_size"));
        if (p.view.half_size.minCoeff() <= 0)
            view->failAt("half_size", "must be positive");
        if (view->has("anchor_instance") && !view->value().at("anchor_instance").is_null())
            p.view.anchor_instance = view->child("anchor_instance").string();
    }
    if (root.has("marker_map") && !j.at("marker_map").is_null())
        p.marker_map = embedded(source, "/marker_map",
                                [&] { return parseMarkerMap(j.at("marker_map"), source); });
    if (root.has("topo_map") && !j.at("topo_map").is_null()) {
        ProjectTopoMap t;
        t.map = embedded(source, "/topo_map",
                         [&] { return parseTopoMap(j.at("topo_map"), source, t.map_id); });
        // Absent: the robot knows the nodes by the labels they have (no name given since).
        if (const auto labels = root.optionalArray("topo_robot_labels")) {
            if (labels->size() != t.map.nodes.size())
                root.failAt("topo_robot_labels", "expected one label per node of topo_map (" +
                                                     std::to_string(t.map.nodes.size()) + ")");
            for (const auto& item : labels->items())
                t.robot_labels.push_back(item.string());
        } else {
            for (int n = 0; n < int(t.map.nodes.size()); ++n)
                t.robot_labels.push_back(t.map.label(n));
        }
        p.topo_map = std::move(t);
    } else if (root.has("topo_robot_labels")) {
        root.failAt("topo_robot_labels", "labels without a topo_map");
    }
    if (const auto robots = root.optionalArray("robots")) {
        for (const auto& item : robots->items()) {
            item.expectObject();
            item.rejectUnknownKeys({"name", "host", "port", "tls"});
            ProjectRobot r{item.requireNonEmptyString("name"), item.requireNonEmptyString("host"),
                           item.requireIntegerIn("port", 1, 65535),
                           item.optionalBool("tls", false)};
            for (const auto& other : p.robots)
                if (other.name == r.name)
                    item.failAt("name", "a second robot named \"" + r.name + "\"");
            p.robots.push_back(std::move(r));
        }
    }
    return p;
}

} // namespace waymark::studio
