#include "eval/scenario_runner.hpp"
#include "sim/scenario.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace waymark;

namespace {
// A T-shaped building: 15 m corridor A-B with a 10 m branch at B to a dead end C.
constexpr const char* kScenario = R"({
  "format": "waymark-scenario", "version": 1, "name": "tee",
  "world": { "format": "waymark-world", "version": 1, "name": "tee",
             "corridors": { "width": 2.4, "nodes": { "A": [0, 0], "B": [15, 0], "C": [15, 10],
                                                      "D": [30, 0] },
                            "edges": [["A", "B"], ["B", "C"], ["B", "D"]] },
             "ceiling": { "height": 2.6, "spacing": 5.0, "light_length": 1.2, "light_width": 0.15 } },
  "modality": "lights", "seed": 3,
  "robot": { "wheel_base": 0.4, "speed": 0.4,
             "odometry": { "left_scale": 1.002, "right_scale": 0.998, "noise": 0.01 } },
  "learn": { "tour": ["A", "B", "C", "B", "D"], "mark_crossings": true }
})";
} // namespace

TEST(LearningPipeline, LearnsEveryLightOfASmallScenario) {
    const Scenario s = parseScenario(nlohmann::ordered_json::parse(kScenario), "tee.json", ".");
    const ScenarioOutcome out = runScenario(s);
    // World: node lights A, B, C, D; A-B and B-D have 2 interior lights each, B-C has 1.
    ASSERT_EQ(s.world.lights.size(), 9u);
    const auto& f = out.learning_figures;
    EXPECT_EQ(f.world_lights_passed, 9);
    EXPECT_EQ(f.false_detections, 0);
    EXPECT_EQ(f.missed_lights, 0);
    // B-C is driven twice (dead end): its light, B and C appear twice; C once only if the
    // turn-round keeps it in view: so 9 + 2 or 9 + 3 instances.
    EXPECT_GE(f.light_instances, 11);
    EXPECT_LE(f.light_instances, 12);
    EXPECT_NEAR(f.distance_m, 15 + 10 + 10 + 15, 0.5);
    // B is a crossing (degree 3, visited twice) and labelled at each visit; so is C.
    int labelledB = 0;
    for (const auto& l : out.learning.map.lights) {
        if (l.crossing == std::optional<std::string>("B")) {
            ++labelledB;
            EXPECT_EQ(l.truth, std::optional<std::string>("N:B"));
        }
    }
    EXPECT_EQ(labelledB, 2);
    EXPECT_EQ(out.report["learning"]["missed_lights"], 0);
    EXPECT_EQ(out.report["scenario"], "tee");
}
