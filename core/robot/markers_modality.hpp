#pragma once

#include "markers/code_detector.hpp"
#include "markers/link_spot.hpp"
#include "markers/marker_explorer.hpp"
#include "markers/marker_map.hpp"
#include "markers/marker_mission.hpp"
#include "markers/marker_navigation.hpp"
#include "markers/observation_sweep.hpp"
#include "robot/modality.hpp"

#include <map>
#include <memory>
#include <optional>
#include <set>

namespace waymark {

// The DataMatrix modality (humanoid-datamatrix-navigation.txt): a humanoid sweeps its head at
// observation points to map the codes around it, then walks to a destination by move
// commands, localising itself from the codes between moves.
class MarkersModality final : public Modality {
  public:
    explicit MarkersModality(ModalityHost host) : host_(host) {}

    static constexpr std::string_view kName = "markers";
    std::string_view name() const override { return kName; }
    CommandResult canLearn() const override;
    std::vector<std::string_view> learnModes() const override { return {"supervised", "auto"}; }
    void startLearning(std::string_view mode) override;
    CommandResult mark(const protocol::LearnMark& request, std::uint64_t& ticket) override;
    std::optional<std::string> holdsStill() const override;
    CommandResult checkCarryWhileLearning() const override;
    void tickLearning() override;
    std::optional<std::pair<double, double>> learningDrive() override;
    CommandResult canStopLearning() const override;
    CommandResult stopLearning(std::string& mapId) override;
    void abandonLearning() override;
    std::vector<MarkOutcome> takeMarkOutcomes() override;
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
    std::optional<MissionEnd> tickNavigating() override;
    void endMission() override;
    void fillTelemetry(Telemetry& t, bool learning) const override;

    // The current marker map, nothing before one is learned.
    const std::optional<MarkerMap>& map() const { return map_; }
    // Installs a marker map learned elsewhere (a file, another run); missions are cleared.
    void setMap(MarkerMap map);
    // What the navigator did in the running mission, else in the last one; nothing before any.
    std::optional<MarkerNavResult> navResult() const;

    // Automatic learning: whether it runs, and whether it has ended (no goal left).
    bool learningAuto() const { return auto_; }
    bool explored() const { return explored_; }

  private:
    // Starts the head sweep at a new observation point; `walked_from` is the point the robot
    // walked from in a straight line (empty: brought by the operator).
    void startSweep(const std::string& point, const std::string& walked_from);
    // Learning on its own: the sweep at a new automatically named point.
    void observeHere(const std::string& walked_from);
    // The sonar scan after a point's sweep (turns in place, one reading per heading): takes the
    // next reading and turns on, or keeps the scan and chooses the next goal after the last.
    void scanStep();
    // One control period of automatic learning between sweeps: turn, walk, choose a goal.
    void tickExploring();
    // Picks the next goal and starts toward it, or ends the learning.
    void chooseGoal();
    // Starts the walk's next leg.
    void nextLeg();
    // Starts the navigator toward `to` (the exploration map's frame) from explorePose().
    void startWalk(const Eigen::Vector2d& to);
    // Turns the robot toward the goal's spot (for the sonars).
    void faceSpot();
    // Walks to the goal's spot if the sonars find the line free, else tries another goal.
    void checkLineAndGo();
    // After a sweep past an opening that mapped nothing because its codes were beyond the
    // proven range: walks on along the line (once, where the sonars find it free) to sweep
    // again; false if not.
    bool stepDeeper(const protocol::LearnMarkReply& point);
    // After `room` joined the map weakly (by a walk, or through one code) from `from`: walks
    // straight back by dead reckoning in steps of link_step_m, sweeping at every stop, the last
    // beside `from`; the stops link the two sides by their codes and by a second walk.
    void walkBack(const std::string& room, const std::string& from);
    // The walk back's next step after a stop's sweep (`added`: the stop was kept), or after the
    // last stop the walk to a spot that reads both sides of the door (goLink); false when
    // neither follows.
    bool nextBackStep(const std::string& stop, bool added);
    // After the walk back: where no stop read codes of both sides, works out the spots beside
    // the door that should (findLinkSpots) and walks to the best; false if there is none.
    bool goLink();
    // Walks to the next link spot left (after one the sonars found blocked, or whose sweep
    // read no code of one side); false when none is left.
    bool nextLinkSpot();
    // Returns whether the goal walked to is of this kind (its code's prefix: "back/", "open/",
    // "step/", "link/").
    bool goalIs(std::string_view kind) const;
    // Returns the index of the global map being learned that holds `point` (the count of maps
    // when none does).
    size_t mapHolding(const std::string& point) const;
    // Returns the labels of the codes `point`'s local map holds.
    std::set<std::string> labelsAt(const std::string& point) const;
    // Starts toward goal_ from at_: the passages to its point, then its line.
    void startGoal();
    // Forgets what the last goal left behind (before a new goal or a new learning).
    void resetGoalState();
    // Where the robot is in the exploration map: its point's pose, or the last walk's estimate.
    std::optional<Pose2> explorePose() const;
    // Ends automatic learning (event "explored"), saying why.
    void finishExploring(const std::string& why);
    // Runs one request of `nav` (walk or look); returns the request kind once it is Done or
    // Failed, nothing while it goes on.
    std::optional<MarkerNavRequestKind> driveNavigator(MarkerNavigator& nav, bool& walkIssued);
    // Takes one head image at `yaw`; returns its decoded codes and charges the processing time.
    std::vector<DetectedCode> lookWithHead(double yaw);
    std::vector<CodeInBody> codesInBody(const std::vector<DetectedCode>& codes, double yaw) const;
    bool headBusy() const;

    ModalityHost host_;
    std::optional<MarkerMap> map_; // the current marker map
    std::string mapId_;
    MarkerMap learning_; // the map being learned
    std::unique_ptr<ObservationSweep> sweep_;
    std::uint64_t sweepTicket_ = 0, nextTicket_ = 1;
    std::vector<MarkOutcome> outcomes_;
    double headFreeAt_ = 0.0, headYaw_ = 0.0;
    std::map<std::string, MarkerMission> missions_;
    GlobalMap navMap_; // the global map of the running mission (the navigator's)
    std::unique_ptr<MarkerNavigator> navigator_;
    std::optional<MarkerNavResult> lastResult_; // the ended mission's navigator result
    bool walkIssued_ = false;
    double startDistance_ = 0.0;
    std::optional<Pose2> pose_; // last fix, carried by the moves since

    // Automatic learning (learn.start mode "auto").
    bool auto_ = false, explored_ = false;
    // What follows the single move under way: the sweep after the turn about at the start,
    // a new goal after walking back from a point that linked to nothing, the sonar check after
    // facing an unchecked line, the next sonar reading of a scan.
    enum class AfterMove { Nothing, Sweep, ChooseGoal, CheckLine, Scan };
    AfterMove afterMove_ = AfterMove::Nothing;
    bool turnedAtStart_ = false;
    bool standing_ = false; // at point at_ since its sweep (not walked off and lost)
    bool toFrom_ = false;   // walking to the point an unchecked line starts from
    std::string at_;        // the observation point the robot stands at (or last stood at)
    std::string sweepFrom_; // walked_from of the sweep running
    ExploreTried tried_;
    std::optional<MarkerExploreGoal> goal_;
    GlobalMap exploreMap_; // the navigator's map while walking to goal_
    std::unique_ptr<MarkerNavigator> explorer_;
    std::vector<Eigen::Vector2d> legs_; // the walk's targets after the current one
    bool exploreWalk_ = false;
    std::optional<Pose2> exploreStart_; // where the next walk starts from (nothing: relocalize)
    SonarScans scans_;                  // the scans of the points kept
    std::vector<double> scanRanges_;    // the scan before the coming sweep
    std::string scanPoint_;             // the point scanned
    bool halfway_ = false;   // back halfway from a spot that linked to nothing, to look again
    bool deeper_ = false;    // stepped on past an opening whose codes were all too far
    size_t aimStep_ = 0;     // looking about for an opening the sonars missed: the next turn
    double aimOffset_ = 0.0; // and how far the robot is turned from the spot's direction
    std::string returnTo_;   // the point a room just joined weakly was walked from
    double backLeft_ = 0.0;  // the walk back: what is left of it after the current step ...
    double backStep_ = 0.0;  // ... in steps this long
    std::vector<std::string> backStops_;  // the room's point and the stops kept, in walk order
    std::set<std::string> backRoom_;      // the codes the room brought to the map
    std::vector<LinkSpot> linkSpots_;     // the link spots not tried yet, best first ...
    size_t linkMap_ = 0;                  // ... in this global map ...
    std::string linkRoom_;                // ... for the room of this point ...
    std::set<std::string> linkRoomCodes_; // ... and its codes
    std::optional<double> linkFacing_;    // the heading to sweep at the link spot walked to
    Eigen::Vector2d lineFrom_ = Eigen::Vector2d::Zero(); // the checked line's start ...
    double lineFree_ = 0.0; // ... and how far the sonars found it free (0: not checked yet)
};

} // namespace waymark
