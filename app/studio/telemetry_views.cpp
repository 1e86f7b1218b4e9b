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
    // The same segment in the local view and on the user map, carried like the robot.
    std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> ends;
    if (ours && static_cast<size_t>(e.mission->step) < v.doc->mission()->steps.size())
        if (const auto* s = std::get_if<SegmentStep>(
                &v.doc->mission()->steps[static_cast<size_t>(e.mission->step)]))
            ends = std::make_pair(s->from, s->to);
    v.localView->setActiveSegment(ends);
    std::optional<std::pair<QPointF, QPointF>> onUserMap;
    if (ends) {
        const Eigen::Vector2d d = ends->second - ends->first;
        const double heading = std::atan2(d.y(), d.x());
        const auto a = v.doc->robotPoseOnUserMap(Pose2(ends->first, heading));
        const auto b = v.doc->robotPoseOnUserMap(Pose2(ends->second, heading));
        if (a && b)
            onUserMap = std::make_pair(QPointF(a->x(), a->y()), QPointF(b->x(), b->y()));
    }
    v.userMap->setActiveSegment(onUserMap);
    const std::optional<Pose2> onUser = v.doc->robotPoseOnUserMap(estimate);
    v.userMap->setRobotPose(onUser);
    // Following: recentre the local view before the robot leaves its window (60 % of the
    // half size from the centre), not on every sample, so the operator can still look around.
    if (v.followRobot && e.state == RobotState::Navigating && onUser && v.doc->userMap()) {
        const LocalView& lv = v.doc->localView();
        const Eigen::Vector2d off = (onUser->t - lv.centre).cwiseAbs();
        if (off.x() > 0.6 * lv.half_size.x() || off.y() > 0.6 * lv.half_size.y())
            v.doc->setObservationPoint(QPointF(onUser->x(), onUser->y()));
    }
    v.plot->addSample(e.t, error, static_cast<double>(e.corrections.value_or(0)),
                      std::abs(e.velocity.v));
}

} // namespace waymark::studio
