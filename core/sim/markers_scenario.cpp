#include "sim/markers_scenario.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <set>

namespace waymark {

namespace {

// Reads [x, y] or, when `with_theta`, [x, y] or [x, y, theta].
Pose2 readPose(const JsonCursor& c, bool with_theta) {
    c.expectArray();
    const size_t n = c.size();
    if (n != 2 && !(with_theta && n == 3))
        c.fail(std::string("expected ") + (with_theta ? "[x, y] or [x, y, theta]" : "[x, y]") +
               ", got " + std::to_string(n) + " numbers");
    return Pose2(c.at(0).number(), c.at(1).number(), n == 3 ? wrapAngle(c.at(2).number()) : 0.0);
}

MarkersCameraSpec parseCamera(const JsonCursor& c) {
    c.rejectUnknownKeys({"width", "height", "hfov_deg", "vfov_deg", "height_m"});
    MarkersCameraSpec cam;
    // The field list names `height` twice (image rows and mounting height): the
    // image keeps `height`, the mounting height above the floor is `height_m`.
    // An image beyond 65536 pixels a side is no camera; an unchecked cast would wrap it.
    cam.width = c.optionalIntegerIn("width", cam.width, 0, 65536);
    cam.height = c.optionalIntegerIn("height", cam.height, 0, 65536);
    if (cam.width < 16 || cam.height < 16)
        c.fail("the image must be at least 16x16 pixels");
    cam.hfov_deg = c.optionalPositive("hfov_deg", cam.hfov_deg);
    cam.vfov_deg = c.optionalPositive("vfov_deg", cam.vfov_deg);
    if (cam.hfov_deg >= 170 || cam.vfov_deg >= 170)
        c.fail("fields of view must be below 170 degrees");
    return cam;
}

// Reads the scenario's tasks into `spec` and returns it.
MarkersSpec parseMarkersTasks(const JsonCursor& root, MarkersSpec spec);

} // namespace

MarkersSpec parseMarkersSpec(const JsonCursor& root, const World& world) {
    MarkersSpec spec;
    if (world.codes.empty())
        root.fail("the markers modality needs a world with codes");
    MarkersRobotSpec& robot = spec.robot;
    if (const auto r = root.optionalObject("robot")) {
        r->rejectUnknownKeys({"move_length", "walk_speed", "turn_speed", "image_ms",
                              "head_yaw_limit_deg", "code_size", "camera", "wear", "free_floor",
                              "adapt_move_length"});
        robot.move_length = r->optionalPositive("move_length", robot.move_length);
        robot.free_floor = r->optionalBool("free_floor", robot.free_floor);
        robot.adapt_move_length = r->optionalBool("adapt_move_length", robot.adapt_move_length);
        robot.walk_speed = r->optionalPositive("walk_speed", robot.walk_speed);
        robot.turn_speed = r->optionalPositive("turn_speed", robot.turn_speed);
        robot.image_ms = r->optionalNonNegative("image_ms", robot.image_ms);
        robot.code_size = r->optionalPositive("code_size", robot.code_size);
        if (const auto lim = r->optionalChild("head_yaw_limit_deg"))
            robot.head_yaw_limit = lim->positive() * std::numbers::pi / 180.0;
        if (const auto cam = r->optionalObject("camera")) {
            robot.camera = parseCamera(*cam);
            robot.camera.height_m = cam->optionalPositive("height_m", robot.camera.height_m);
        }
        if (const auto wear = r->optionalObject("wear")) {
            for (const auto& [name, w] : wear->members()) {
                w.expectObject();
                w.rejectUnknownKeys(
                    {"heading_bias", "heading_sd", "distance_scale", "distance_sd"});
                MarkersWearSpec ws;
                ws.name = name;
                ws.heading_bias = w.optionalNumber("heading_bias", 0.0);
                ws.heading_sd = w.optionalNonNegative("heading_sd", 0.0);
                ws.distance_scale = w.optionalPositive("distance_scale", 1.0);
                ws.distance_sd = w.optionalNonNegative("distance_sd", 0.0);
                robot.wear.push_back(ws);
            }
        }
    }
    if (robot.wear.empty())
        robot.wear.push_back({"robot"}); // a robot without wear
    const JsonCursor learn = root.requireObject("learn");
    learn.rejectUnknownKeys({"mode", "start", "observation_points", "images_per_code"});
    const std::int64_t n = learn.optionalInteger("images_per_code", 15);
    if (n < 1 || n > 1000)
        learn.child("images_per_code").fail("must be between 1 and 1000, got " + std::to_string(n));
    spec.learn.images_per_code = static_cast<int>(n);
    if (learn.has("mode")) {
        const JsonCursor mode = learn.child("mode");
        const std::string m = mode.string();
        if (m != "supervised" && m != "auto")
            mode.fail("expected \"supervised\" or \"auto\", got " + mode.value().dump());
        spec.learn.automatic = m == "auto";
    }
    if (spec.learn.automatic) {
        // The robot explores from where it stands; it chooses its observation points.
        if (learn.has("observation_points"))
            learn.child("observation_points")
                .fail("automatic learning chooses its own observation points: leave them out");
        spec.learn.start = readPose(learn.child("start"), true);
        return parseMarkersTasks(root, spec);
    }
    if (learn.has("start"))
        learn.child("start").fail("only automatic learning (\"mode\": \"auto\") starts "
                                  "from a pose; supervised learning visits observation_points");
    const JsonCursor points = learn.requireArray("observation_points");
    if (points.size() == 0)
        points.fail("needs at least one observation point");
    std::set<std::string> names;
    for (const JsonCursor& p : points.items()) {
        p.expectObject();
        p.rejectUnknownKeys({"name", "x", "y", "theta"});
        ObservationPointSpec op;
        op.name = p.requireNonEmptyString("name");
        if (!names.insert(op.name).second)
            p.child("name").fail("duplicate observation point \"" + op.name + "\"");
        op.pose = Pose2(p.requireNumber("x"), p.requireNumber("y"),
                        wrapAngle(p.optionalNumber("theta", 0.0)));
        spec.learn.observation_points.push_back(op);
    }
    return parseMarkersTasks(root, spec);
}

namespace {

MarkersSpec parseMarkersTasks(const JsonCursor& root, MarkersSpec spec) {
    const JsonCursor tasks = root.requireArray("tasks");
    for (const JsonCursor& t : tasks.items()) {
        t.expectObject();
        t.rejectUnknownKeys({"name", "from", "to", "runs_per_robot"});
        MarkersTask task;
        task.name = t.requireNonEmptyString("name");
        task.from = readPose(t.child("from"), true);
        task.to = readPose(t.child("to"), false).t;
        const std::int64_t runs = t.optionalInteger("runs_per_robot", 1);
        if (runs < 1 || runs > 100)
            t.child("runs_per_robot")
                .fail("must be between 1 and 100, got " + std::to_string(runs));
        task.runs_per_robot = static_cast<int>(runs);
        spec.tasks.push_back(task);
    }
    return spec;
}

} // namespace

} // namespace waymark
