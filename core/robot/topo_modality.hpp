#pragma once

#include "robot/modality.hpp"
#include "topo/corridor_driver.hpp"
#include "topo/topo_belief.hpp"
#include "topo/topo_explorer.hpp"
#include "topo/topo_mission.hpp"
#include "topo/topo_planner.hpp"

#include <map>
#include <memory>

namespace waymark {

// What the topological modality did at one junction (for reports and the studio).
struct TopoJunctionLog {
    double t = 0.0;
    CorridorType type = 0;
    double length = 0.0;
    TurnAction action = TurnAction::Forward;
    int observations = 0; // depth frames the classifier fused
    Pose2 odometry;
    int node = -1; // exploring: the explorer's node reached (before the map is renumbered)
};

// The topological modality (topological-corridor-navigation.txt): learning is autonomous
// exploration with loop closing (§IV); a mission localises the robot on the map by Markov
// localisation when it does not know its state, then turns at junctions along the shortest
// way to a place on a branch.
class TopoModality final : public Modality {
  public:
    explicit TopoModality(ModalityHost host) : host_(host) {}

    static constexpr std::string_view kName = "topo";
    std::string_view name() const override { return kName; }
    CommandResult canLearn() const override;
    std::vector<std::string_view> learnModes() const override { return {"auto"}; }
    void startLearning(std::string_view mode) override;
    CommandResult mark(const protocol::LearnMark& request, std::uint64_t& ticket) override;
    void tickLearning() override {}
    std::optional<std::pair<double, double>> learningDrive() override;
    CommandResult stopLearning(std::string& mapId) override;
    void abandonLearning() override;
    void carried() override { known_.reset(); }

    std::string mapId() const override { return map_ ? mapId_ : std::string(); }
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
    void endMission() override;
    void fillTelemetry(Telemetry& t, bool learning) const override;

    // The current topological map, nothing before one is learned or installed.
    const std::optional<TopoMap>& map() const { return map_; }
    // Installs a map learned elsewhere (a file); missions are cleared, the state is unknown.
    void setMap(TopoMap map, std::string id);
    // The explorer while learning (its map, tests and closures), nullptr otherwise.
    const TopoExplorer* explorer() const { return explorer_.get(); }
    // The localisation belief of the running mission (empty when the state is known).
    const TopoBelief& belief() const { return belief_; }
    // The robot's state on the map when known.
    const std::optional<TopoState>& state() const { return known_; }
    // Every junction reached during the current learning or the last mission.
    const std::vector<TopoJunctionLog>& junctions() const { return log_; }
    // The junctions it took to localise in the last mission (-1: not localised, 0: known).
    int junctionsToLocalize() const { return localizedAfter_; }
    const CorridorDriver& driver() const { return driver_; }

  private:
    // Takes a depth frame when one is due and returns its observation.
    std::optional<CorridorObservation> look();
    TurnAction navigateAt(const JunctionArrival& a, std::optional<double>& stopAfter,
                          std::string& failure);

    ModalityHost host_;
    std::optional<TopoMap> map_;
    std::string mapId_;
    int mapCount_ = 0;
    std::unique_ptr<TopoExplorer> explorer_;
    double exploreFrom_ = 0.0;
    bool exploredAll_ = false;
    CorridorDriver driver_;
    double nextFrame_ = 0.0;
    std::map<std::string, TopoMission> missions_;
    std::string running_;
    std::optional<TopoState> known_;
    TopoBelief belief_;
    int arrivals_ = 0, localizedAfter_ = -1;
    std::optional<TopoDestination> goal_;
    bool onGoalBranch_ = false;
    std::string failure_;
    std::vector<TopoJunctionLog> log_;
    std::mt19937 rng_{7};
};

} // namespace waymark
