// Golden files of the formats (tests/data/golden, README there): each is read and written back
// with the project's own code and must come out byte for byte the same, so that a format
// change is deliberate. WAYMARK_UPDATE_GOLDEN=1 rewrites them from what the code now writes.
#include "base/json_file.hpp"
#include "eval/scenario_runner.hpp"
#include "lights/robot_map.hpp"
#include "lights/user_map.hpp"
#include "route/route.hpp"
#include "sim/scenario.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace waymark;
namespace fs = std::filesystem;

namespace {

const fs::path kGolden = fs::path(WAYMARK_TEST_DATA_DIR) / "golden";

bool updating() {
    const char* v = std::getenv("WAYMARK_UPDATE_GOLDEN");
    return v && std::string(v) == "1";
}

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Writes `j` as the tools write it (writeJsonFileAtomic) and returns the text.
std::string asWritten(const nlohmann::ordered_json& j) {
    const fs::path tmp =
        fs::temp_directory_path() /
        ("waymark-golden-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         ".json");
    writeJsonFileAtomic(tmp.string(), j);
    std::string text = readAll(tmp);
    fs::remove(tmp);
    return text;
}

// Compares (or, updating, replaces) golden file `name` with `text`.
void expectGolden(const std::string& name, const std::string& text) {
    const fs::path path = kGolden / name;
    if (updating()) {
        writeFileAtomic(path.string(), text);
        return;
    }
    const std::string golden = readAll(path);
    ASSERT_FALSE(golden.empty()) << path << " is missing";
    EXPECT_TRUE(golden == text) << name << " no longer round-trips byte for byte: the format or "
                                << "its writer changed. If on purpose, rerun with "
                                   "WAYMARK_UPDATE_GOLDEN=1 and review the diff";
}

// Returns the JSON's shape: keys in order, value types, strings of enumerations; numbers and
// free text replaced by their type, so that a report compares across machines.
nlohmann::ordered_json shape(const nlohmann::ordered_json& j) {
    if (j.is_object()) {
        nlohmann::ordered_json out = nlohmann::ordered_json::object();
        for (const auto& [k, v] : j.items())
            out[k] = shape(v);
        return out;
    }
    if (j.is_array()) {
        // Every distinct element shape, in order of first appearance: a field changed in
        // any element shows, while the count of alike elements (events, rows) may vary.
        nlohmann::ordered_json out = nlohmann::ordered_json::array();
        for (const auto& e : j) {
            nlohmann::ordered_json s = shape(e);
            if (std::find(out.begin(), out.end(), s) == out.end())
                out.push_back(std::move(s));
        }
        return out;
    }
    if (j.is_number())
        return "number";
    if (j.is_boolean())
        return "boolean";
    if (j.is_null())
        return "null";
    return "string";
}

} // namespace

TEST(Golden, RobotMapRoundTrips) {
    const RobotMap m = loadRobotMap((kGolden / "robot-map.json").string());
    EXPECT_GT(m.lights.size(), 3u);
    expectGolden("robot-map.json", asWritten(robotMapToJson(m)));
}

TEST(Golden, UserMapRoundTrips) {
    const UserMap u = loadUserMap((kGolden / "user-map.json").string());
    EXPECT_FALSE(u.cycles.empty());
    expectGolden("user-map.json", asWritten(userMapToJson(u)));
}

TEST(Golden, RouteAndMissionRoundTrip) {
    expectGolden("route.json",
                 asWritten(routeToJson(loadRoute((kGolden / "route.json").string()))));
    const Mission m = loadMission((kGolden / "mission.json").string());
    EXPECT_FALSE(m.steps.empty());
    expectGolden("mission.json", asWritten(missionToJson(m)));
}

TEST(Golden, ScenarioReportKeepsItsShape) {
    // The report of the tiny scenario (tests/cli/data): same fields, same order, same types.
    // Its numbers depend on floating point and are not compared here (the pipeline tests
    // check what they mean).
    const Scenario s =
        loadScenario((fs::path(WAYMARK_SOURCE_DIR) / "tests/cli/data/tiny.scenario.json").string());
    const ScenarioOutcome out = runScenario(s, SimulationSettings{});
    const nlohmann::ordered_json now = shape(out.report);
    const fs::path path = kGolden / "scenario-report.json";
    if (updating()) {
        writeJsonFileAtomic(path.string(), out.report);
        return;
    }
    const nlohmann::ordered_json golden = shape(readOrderedJsonFile(path.string()));
    EXPECT_EQ(golden.dump(1), now.dump(1)) << "the scenario report's fields changed";
}
