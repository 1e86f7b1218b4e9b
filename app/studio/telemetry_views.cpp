#include "telemetry_views.hpp"

#include "marker_map_dock.hpp"
#include "project_document.hpp"
#include "robot_console.hpp"
#include "robot_map_dock.hpp"
#include "topo_map_dock.hpp"

#include "local_view_widget.hpp"
#include "map_scenes.hpp"
#include "telemetry_plot.hpp"

#include <cmath>

namespace waymark::studio {

using namespace waymark::protocol;

void showTelemetry(const TelemetryEvent& e, const TelemetryViews& v) {
    const Pose2 estimate(e.pose.x, e.pose.y, e.pose.theta);
    std::optional<Pose2> truth;
    if (e.truth_pose)
        truth = Pose2(e.truth_pose->x, e.truth_pose->y, e.truth_pose->theta);
    // The robot's own error against the map near it (simulation only): the estimate and
    // the world truth live in different frames, so the daemon compares them locally.
    const std::optional<double> error = e.pose_error_m;
    v.robotMap->scene()->setRobotPose(estimate, truth);
    v.markerMap->setLivePose(estimate);
    if (e.topo) {
        // A topological mission: the robot's state on the graph, or what it believes.
        std::optional<TopoState> state;
        if (e.topo->state)
            state = TopoState{int(e.topo->state->branch), int(e.topo->state->toward)};
        v.topoMap->setRobotState(state);
        std::vector<std::pair<TopoState, double>> beliefs;
        for (const auto& [s, p] : e.topo->belief)
            beliefs.emplace_back(TopoState{int(s.branch), int(s.toward)}, p);
        v.topoMap->setBeliefs(beliefs);
    }
    // The robot in all three views: the local view carries it through its nearest record.
    const bool learning = e.state == RobotState::Learning;
    v.localView->setRobotPose(v.doc->robotMap() && !learning ? std::optional<Pose2>(estimate)
                                                             : std::nullopt);
    // The step being driven, when the robot drives the mission this console uploaded from
    // the document (another's mission has another numbering).
    const bool ours = e.mission && v.doc->mission() &&
                      QString::fromStdString(e.mission->id) == v.console->missionId();
    v.robotMap->scene()->setActiveStep(
        ours ? std::optional<size_t>(static_cast<size_t>(e.mission->step)) : std::nullopt);
    v.userMap->setRobotPose(v.doc->robotPoseOnUserMap(estimate));
    v.plot->addSample(e.t, error, static_cast<double>(e.corrections.value_or(0)),
                      std::abs(e.velocity.v));
}

} // namespace waymark::studio
