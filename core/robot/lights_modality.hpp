#pragma once

#include "lights/robot_map_builder.hpp"
#include "nav/mission_executor.hpp"
#include "nav/nav_trace.hpp"
#include "robot/modality.hpp"
#include "route/route.hpp"

#include <deque>
#include <map>
#include <memory>
#include <random>

namespace waymark {

// The ceiling-lights modality (ceiling-lights-user-map.txt): a robot map learned from ceiling
// images and odometry, missions of segments and jumps driven with light corrections fused
// retroactively at each image's exposure time.
class LightsModality final : public Modality {
  public:
    explicit LightsModality(ModalityHost host);

    static constexpr std::string_view kName = "lights";
    std::string_view name() const override { return kName; }
    void startLearning(std::string_view mode) override;
    CommandResult mark(const protocol::LearnMark& request, std::uint64_t& ticket) override;
    void tourMark(const std::string& label) override { pendingMark_ = label; }
    CommandResult checkCarryWhileLearning() const override;
    void tickLearning() override;
    CommandResult stopLearning(std::string& mapId) override;
    void abandonLearning() override { builder_.reset(); }
    std::string mapId() const override { return map_ ? map_->map_id : std::string(); }
    void clearMap() override;
    void restoreMap(const protocol::MapGetReply& saved) override;
    std::optional<protocol::MapGetReply> mapReply() const override;
    bool readsMission(const nlohmann::ordered_json& doc) const override;
    CommandResult uploadMission(const nlohmann::ordered_json& doc, const std::string& id) override;
    bool hasMission(const std::string& id) const override { return missions_.count(id) > 0; }
    void dropMission(const std::string& id) override { missions_.erase(id); }
    std::vector<std::string> missionIds() const override { return missionKeys(missions_); }
    std::optional<nlohmann::ordered_json> missionDocument(const std::string& id) const override;
    CommandResult startMission(const std::string& id) override;
    std::pair<double, double> control() override;
    std::optional<MissionEnd> tickNavigating() override;
    void pauseNavigation() override { pending_.clear(); } // images of a motion that stopped
    void endMission() override;
    void fillTelemetry(Telemetry& t, bool learning) const override;

    // Installs `map` as this modality's map (its missions are cleared).
    void setMap(const RobotMap& map);
    const std::optional<RobotMap>& map() const { return map_; }
    // Returns stored mission `id`, nullptr when there is none.
    const Mission* mission(const std::string& id) const;
    // What the navigation did during the current or last mission (capped in length).
    const std::vector<NavTraceEvent>& navTrace() const { return navTrace_; }

  private:
    struct PendingImage {
        double t, ready;
        size_t light;
        cv::Mat image;
    };
    void trace(NavTraceEvent event);
    // Handles one processed image: a correction, a rejection or nothing seen.
    void useImage(PendingImage img);

    ModalityHost host_;
    std::optional<RobotMap> map_;
    // Pushes a light of the map being learned as event.learn "light".
    void announceLight(const LiveLightRecord& record);
    std::unique_ptr<RobotMapBuilder> builder_;
    std::optional<std::string> pendingMark_;
    double nextCapture_ = 0;
    std::map<std::string, Mission> missions_;
    std::string activeMission_;
    std::unique_ptr<MissionExecutor> executor_;
    std::deque<PendingImage> pending_;
    std::vector<NavTraceEvent> navTrace_;
    double fixTravelled_ = 0.0; // host_.travelled at the last correction (or the mission start)
    std::mt19937 rng_;
};

} // namespace waymark
