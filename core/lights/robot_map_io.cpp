// Reading and writing the robot-map format (DESIGN.md §3, docs/formats.md).
#include "base/input_error.hpp"
#include "base/json_fields.hpp"
#include "base/json_file.hpp"
#include "base/sha256.hpp"
#include "lights/robot_map.hpp"
#include "lights/trajectory_json.hpp"

#include <cmath>
#include <set>

namespace waymark {
namespace {

constexpr const char* kFormat = "waymark-robot-map";

nlohmann::ordered_json contentJson(const RobotMap& map) {
    nlohmann::ordered_json traj = trajectoryToJson(map.trajectory);
    nlohmann::ordered_json lights = nlohmann::ordered_json::array();
    for (const auto& l : map.lights) {
        nlohmann::ordered_json o;
        o["id"] = l.id;
        putLightPose(o, l.pose);
        o["index"] = l.index;
        o["crossing"] = l.crossing ? nlohmann::ordered_json(*l.crossing) : nullptr;
        if (l.truth)
            o["truth"] = *l.truth;
        lights.push_back(std::move(o));
    }
    nlohmann::ordered_json j;
    j["metres_per_pixel"] = std::round(map.metres_per_pixel * 1e12) / 1e12;
    j["trajectory"] = std::move(traj);
    j["lights"] = std::move(lights);
    return j;
}

} // namespace

std::string computeMapId(const RobotMap& map) {
    return sha256Hex(contentJson(map).dump());
}

nlohmann::ordered_json robotMapToJson(const RobotMap& map) {
    nlohmann::ordered_json j;
    j["format"] = kFormat;
    j["version"] = 1;
    j["map_id"] = computeMapId(map);
    const nlohmann::ordered_json content = contentJson(map);
    for (const auto& [k, v] : content.items())
        j[k] = v;
    return j;
}

RobotMap parseRobotMap(const nlohmann::ordered_json& j, const std::string& source) {
    checkFormat(j, source, kFormat, 1);
    const JsonCursor root(j, source);
    root.rejectUnknownKeys(
        {"format", "version", "map_id", "metres_per_pixel", "trajectory", "lights"});
    RobotMap map;
    // 0 is written by a map whose camera was never calibrated (no light seen twice).
    map.metres_per_pixel = root.optionalNonNegative("metres_per_pixel", 0.0);
    const JsonCursor traj = root.requireArray("trajectory");
    if (traj.size() == 0)
        traj.fail("the trajectory is empty");
    map.trajectory.reserve(traj.size());
    double lastT = -INFINITY;
    for (const auto& row : traj.items()) {
        row.expectArray();
        if (row.size() != 4)
            row.fail("expected [t, x, y, theta], got " + std::to_string(row.size()) + " values");
        TrajectoryPoint p{row.at(0).number(),
                          Pose2(row.at(1).number(), row.at(2).number(), row.at(3).number())};
        if (p.t < lastT)
            row.at(0).fail("time goes backwards");
        lastT = p.t;
        map.trajectory.push_back(p);
    }
    std::set<std::string> ids;
    for (const auto& item : root.requireArray("lights").items()) {
        item.expectObject();
        item.rejectUnknownKeys({"id", "x", "y", "theta", "index", "crossing", "truth"});
        RobotMapLight l;
        l.id = item.requireNonEmptyString("id");
        if (!ids.insert(l.id).second)
            item.failAt("id", "duplicate light id \"" + l.id + "\"");
        l.pose =
            Pose2(item.requireNumber("x"), item.requireNumber("y"), item.requireNumber("theta"));
        const auto index = item.requireInteger("index");
        if (index < 0 || static_cast<size_t>(index) >= map.trajectory.size())
            item.failAt("index", "must name a trajectory row (0.." +
                                     std::to_string(map.trajectory.size() - 1) + "), got " +
                                     std::to_string(index));
        l.index = static_cast<size_t>(index);
        if (item.has("crossing") && !item.child("crossing").value().is_null())
            l.crossing = item.requireString("crossing");
        if (item.has("truth") && !item.child("truth").value().is_null())
            l.truth = item.requireString("truth");
        map.lights.push_back(l);
    }
    map.map_id = computeMapId(map);
    if (root.has("map_id")) {
        const std::string given = root.requireString("map_id");
        if (given != map.map_id)
            root.failAt("map_id", "does not match the content (file edited or damaged?)");
    }
    return map;
}

RobotMap loadRobotMap(const std::string& path) {
    return parseRobotMap(readOrderedJsonFile(path), path);
}

void saveRobotMap(const RobotMap& map, const std::string& path) {
    writeJsonFileAtomic(path, robotMapToJson(map));
}

} // namespace waymark
