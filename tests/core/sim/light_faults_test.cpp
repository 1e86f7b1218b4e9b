#include "sim/light_faults.hpp"

#include <gtest/gtest.h>

using namespace waymark;

namespace {
World lineOfLights(int n) {
    World w;
    for (int i = 0; i < n; ++i)
        w.lights.push_back({"L" + std::to_string(i), 5.0 * i, 0.0, 0.0, 1.2, 0.15});
    return w;
}
} // namespace

TEST(LightFaults, ListedLightsAndASeededShareOfTheOthersGoDark) {
    const World w = lineOfLights(41);
    FaultSpec f;
    f.lights_off = {"L3"};
    f.lights_off_fraction = 0.1;
    const auto dark = darkLights(w, f, 7);
    EXPECT_EQ(dark.size(), 1u + 4u); // L3, and round(0.1 * 40) of the others
    EXPECT_TRUE(dark.count("L3"));
    EXPECT_EQ(darkLights(w, f, 7), dark) << "the same seed darkens the same lights";
    EXPECT_NE(darkLights(w, f, 8), dark);
    f.lights_off_fraction = 1.0;
    EXPECT_EQ(darkLights(w, f, 7).size(), 41u);
    EXPECT_TRUE(darkLights(w, FaultSpec{}, 7).empty());
}

TEST(LightFaults, TheCameraWorldLacksTheDarkLights) {
    const World w = lineOfLights(5);
    const World lit = withLightsOff(w, {"L1", "L4"});
    ASSERT_EQ(lit.lights.size(), 3u);
    EXPECT_EQ(lit.lights[0].id, "L0");
    EXPECT_EQ(lit.lights[1].id, "L2");
    EXPECT_EQ(lit.lights[2].id, "L3");
}
