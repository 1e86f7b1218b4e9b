#pragma once

#include "geometry/pose2.hpp"
#include "vda5050/order_book.hpp"
#include "vda5050/vda_error.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace waymark::vda {

inline constexpr const char* kVdaVersion = "2.0.0";

// Who the vehicle is on the broker: topics are interface/v2/manufacturer/serialNumber/topic.
struct VehicleId {
    std::string interface_name = "uagv";
    std::string manufacturer = "Waymark";
    std::string serial_number;
};

// Returns why `level` cannot be a topic level (§6.3: A-Z a-z 0-9 _ . : - only), or "" when it
// can.
std::string topicLevelProblem(const std::string& level);
// Returns the topic of `subtopic` ("order", "state", ...) for this vehicle.
std::string topicOf(const VehicleId& id, const std::string& subtopic);
// Returns `t` as the spec's timestamp, ISO 8601 in UTC with milliseconds
// ("2017-04-15T11:40:03.120Z").
std::string isoTimestamp(std::chrono::system_clock::time_point t);

// The header every message starts with (§6.4); headerId counts per topic from 0.
class HeaderCounter {
  public:
    explicit HeaderCounter(VehicleId id) : id_(std::move(id)) {}
    // Returns a new message of `subtopic` holding only its header, and counts it.
    nlohmann::ordered_json next(const std::string& subtopic,
                                std::chrono::system_clock::time_point now);
    const VehicleId& vehicle() const { return id_; }

  private:
    VehicleId id_;
    std::map<std::string, std::uint32_t> counts_;
};

// An action's state in `actionStates` (§6.11).
struct ActionState {
    std::string id, type, status; // status WAITING | INITIALIZING | RUNNING | FINISHED | FAILED
    std::string result;
};

// What the robot reports, for the state message: filled by the bridge from waymarkd.
struct RobotView {
    bool connected = false;
    std::optional<Pose2> pose_on_user_map; // none before the robot holds the user map's map
    double vx = 0.0, omega = 0.0;          // m/s forward, rad/s
    bool driving = false;
    bool paused = false;
    bool estop = false; // stopped by an emergency stop, until the next drive
    std::string map_id; // the user map's robot_map_id (agvPosition.mapId)
};

// Returns the `connection` message (§6.14) with the header `header`.
nlohmann::ordered_json connectionMessage(nlohmann::ordered_json header, const std::string& state);
// Returns the `state` message (§6.10.6): the order's progress from `book`, the robot's pose and
// motion, the action states and errors.
nlohmann::ordered_json stateMessage(nlohmann::ordered_json header, const OrderBook& book,
                                    const RobotView& robot, const std::vector<ActionState>& actions,
                                    const std::vector<VdaError>& errors);
// Returns the `visualization` message (§6.13): pose and velocity only.
nlohmann::ordered_json visualizationMessage(nlohmann::ordered_json header, const RobotView& robot);
// Returns the `factsheet` message (§7) of a Waymark robot: a differential-drive carrier that
// localizes on ceiling lights, plans its own path, and supports the instant actions the bridge
// carries out.
nlohmann::ordered_json factsheetMessage(nlohmann::ordered_json header, double speedMax);

// The instant actions the bridge carries out (and the factsheet lists).
const std::vector<std::string>& supportedInstantActions();

} // namespace waymark::vda
