#include "sim/scenario_runtime_config.hpp"

namespace waymark {

RuntimeConfig runtimeConfigFor(const Scenario& scenario) {
    RuntimeConfig config;
    config.seed = scenario.seed;
    config.nav.tracker.speed = scenario.robot.speed;
    if (const auto& m = scenario.markers) {
        config.markers_nav.move_length = m->robot.move_length;
        config.markers_nav.free_floor = m->robot.free_floor;
        config.markers_nav.adapt_move_length = m->robot.adapt_move_length;
        config.markers_nav.head_yaw_limit = m->robot.head_yaw_limit;
        config.images_per_code = m->learn.images_per_code;
        config.code_size = m->robot.code_size;
        config.head_image_s = m->robot.image_ms / 1000.0;
        config.code_detector = m->robot.code_detector;
    }
    return config;
}

} // namespace waymark
