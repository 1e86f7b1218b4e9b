#pragma once

#include "lights/robot_map.hpp"
#include "lights/user_map.hpp"
#include "route/route.hpp"

#include "route/route_health.hpp"

#include <QGraphicsScene>
#include <QPointF>
#include <QString>

#include <optional>
#include <vector>

namespace waymark::widgets {

class LightsLayerItem;
class LocalViewFrameItem;
class RobotPoseItem;
class TrajectoryItem;

// Builds the user-map scene (paper Fig. 6a) from plain data: corrected trajectory, one light per
// physical light, the route as fuzzy points joined by a line, jump markers, the local-view frame
// and the robot. Each setter replaces only its own layer.
class UserMapScene : public QGraphicsScene {
    Q_OBJECT
  public:
    explicit UserMapScene(QObject* parent = nullptr);

    // `robot` supplies the crossing labels of the instances. Pass nothing to clear.
    void setMaps(const UserMap* user, const RobotMap* robot);
    // The route's waypoints where they fall on the user map, in order.
    void setRoute(const std::vector<QPointF>& waypoints);
    // Places of the user lights where the converted mission jumps.
    void setJumps(const std::vector<QPointF>& places);
    void setRobotPose(const std::optional<Pose2>& pose);
    // The other robots of the building (the Robots dock), each a marker labelled with its name,
    // at user-map poses; empty: none.
    void setFleetPoses(const std::vector<std::pair<QString, Pose2>>& poses);
    // The fleet layer's items: a marker and a label per robot.
    const std::vector<QGraphicsItem*>& fleetItems() const { return fleet_; }
    // The mission segment being driven, its ends on the user map; nothing: none.
    void setActiveSegment(const std::optional<std::pair<QPointF, QPointF>>& ends);
    // The active segment's line, nullptr when none is drawn.
    QGraphicsItem* activeSegmentItem() const { return active_; }
    LocalViewFrameItem* frame() const { return frame_; }
    // The robot's marker (hidden when the robot is not on this map).
    RobotPoseItem* robotItem() const { return robot_; }
    TrajectoryItem* trajectory() const { return trajectory_; }
    LightsLayerItem* lights() const { return lights_; }

  private:
    void clearLayer(std::vector<QGraphicsItem*>& layer);
    void updateSceneRect();

    TrajectoryItem* trajectory_ = nullptr;
    LightsLayerItem* lights_ = nullptr;
    std::vector<QGraphicsItem*> route_, jumps_, fleet_;
    LocalViewFrameItem* frame_ = nullptr;
    RobotPoseItem* robot_ = nullptr;
    QGraphicsItem* active_ = nullptr;
    std::optional<std::pair<QPointF, QPointF>> activeEnds_;
};

// Builds the robot-map scene (paper Fig. 6c): the raw odometry trajectory, every light record
// (records of a light seen several times stand out), the converted mission with its jumps,
// the robot's pose estimate and, in simulation, its true pose as a ghost.
class RobotMapScene : public QGraphicsScene {
    Q_OBJECT
  public:
    explicit RobotMapScene(QObject* parent = nullptr);

    // `user` tells which records share a physical light. Pass nothing to clear.
    void setMaps(const RobotMap* robot, const UserMap* user);
    // Draws `mission` (nothing: clears it); segments flagged in `health` stand out as warnings.
    void setMission(const Mission* mission, const RouteHealth* health = nullptr);
    // Highlights mission step `step` (the one being driven), nothing: none.
    void setActiveStep(const std::optional<size_t>& step);
    // The highlight drawn for the active step (nullptr when none).
    QGraphicsItem* activeStepItem() const { return active_; }
    // The warning overlays drawn for the current mission (one per flagged segment).
    size_t healthWarningItems() const { return warnings_; }
    void setRobotPose(const std::optional<Pose2>& estimate, const std::optional<Pose2>& truth);
    // The other robots holding this map (the Robots dock), at robot-map poses, each labelled.
    void setFleetPoses(const std::vector<std::pair<QString, Pose2>>& poses);
    const std::vector<QGraphicsItem*>& fleetItems() const { return fleet_; }
    LightsLayerItem* lights() const { return lights_; }
    // Outlines, in the robot map, the records the local view shows (`records`) and rings its
    // anchor record: where the local view's window falls in the distorted map. Empty: none.
    void setLocalViewRecords(const std::vector<QPointF>& records,
                             const std::optional<QPointF>& anchor);
    // The outline drawn by setLocalViewRecords (nullptr when none).
    QGraphicsItem* localViewOutline() const { return localOutline_; }

  private:
    void updateSceneRect();

    TrajectoryItem* trajectory_ = nullptr;
    LightsLayerItem* lights_ = nullptr;
    std::vector<QGraphicsItem*> mission_;
    size_t warnings_ = 0;
    const Mission* mission_ptr_ = nullptr;
    QGraphicsItem* active_ = nullptr;
    std::optional<size_t> activeStep_;
    const RobotMap* robot_ = nullptr;
    RobotPoseItem* pose_ = nullptr;
    RobotPoseItem* ghost_ = nullptr;
    QGraphicsItem* localOutline_ = nullptr;
    QGraphicsItem* localAnchor_ = nullptr;
    std::vector<QGraphicsItem*> fleet_;
};

// Returns the trajectory rows as points.
std::vector<QPointF> trajectoryPoints(const std::vector<TrajectoryPoint>& rows);

} // namespace waymark::widgets
