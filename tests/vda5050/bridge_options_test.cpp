// waymark-vda5050's command line: defaults, and a precise message for each bad option.
#include "bridge_options.hpp"

#include <gtest/gtest.h>

using namespace waymark::vda5050;

namespace {

const QString kUserMap = QStringLiteral(WAYMARK_SOURCE_DIR "/tests/data/golden/user-map.json");

QString refusal(QStringList args) {
    args.prepend(QStringLiteral("waymark-vda5050"));
    QString error, output;
    const auto o = parseBridgeOptions(args, error, output);
    return o ? QStringLiteral("(accepted)") : error;
}

} // namespace

TEST(BridgeOptions, DefaultsAndTopics) {
    QString error, output;
    const auto o = parseBridgeOptions({"waymark-vda5050", "--user-map", kUserMap, "--serial", "r-7",
                                       "--broker", "mqtts://broker.site:8884", "--robot",
                                       "10.0.0.7:7601", "--visualization-hz", "0"},
                                      error, output);
    ASSERT_TRUE(o) << error.toStdString();
    EXPECT_EQ(o->mqtt.host, "broker.site");
    EXPECT_EQ(o->mqtt.port, 8884);
    EXPECT_TRUE(o->mqtt.tls);
    EXPECT_EQ(o->robotHost, "10.0.0.7");
    EXPECT_EQ(o->robotPort, 7601);
    EXPECT_EQ(o->vehicle.manufacturer, "Waymark");
    EXPECT_EQ(o->vehicle.serial_number, "r-7");
    EXPECT_DOUBLE_EQ(o->stateIntervalS, 30.0);
    EXPECT_DOUBLE_EQ(o->visualizationHz, 0.0);
    EXPECT_FALSE(o->userMap.lights.empty());
}

TEST(BridgeOptions, BadOptionsAreNamed) {
    const QStringList base{"--user-map", kUserMap, "--serial", "r1"};
    EXPECT_EQ(refusal(base + QStringList{"--broker", "http://h:1"}),
              "--broker: expected mqtt://HOST:PORT or mqtts://HOST:PORT, got \"http://h:1\"");
    EXPECT_EQ(refusal(base + QStringList{"--robot", "nohost"}),
              "--robot: expected HOST:PORT, got \"nohost\"");
    EXPECT_EQ(refusal({"--serial", "r1"}),
              "--user-map is required: node positions are given in the user map's frame");
    EXPECT_EQ(refusal({"--user-map", kUserMap}),
              "--serial is required: it names the vehicle's topics");
    EXPECT_EQ(refusal({"--user-map", kUserMap, "--serial", "r/1"}),
              "--serial: \"r/1\" holds '/' (allowed: A-Z a-z 0-9 _ . : -)");
    EXPECT_EQ(refusal(base + QStringList{"--state-interval", "60"}),
              "--state-interval: at most 30 s (VDA 5050 §6.10)");
    EXPECT_EQ(refusal(base + QStringList{"--visualization-hz", "fast"}),
              "--visualization-hz: expected a number from 0, got \"fast\"");
    EXPECT_TRUE(refusal({"--user-map", "/nonexistent/u.json", "--serial", "r1"})
                    .startsWith("--user-map: "));
    EXPECT_TRUE(refusal(base + QStringList{"--token-file", "/nonexistent/t"})
                    .startsWith("--token-file: /nonexistent/t: "));
}
