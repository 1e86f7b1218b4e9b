#pragma once

#include "map_view.hpp"
#include "route/local_view.hpp"

#include <QMetaType>

#include <optional>
#include <string>
#include <utility>
#include <vector>

Q_DECLARE_METATYPE(waymark::Waypoint)

namespace waymark::widgets {

class RobotPoseItem;

// The local view of paper §4.2 (Fig. 5, 6b): user-map topology with robot-map geometry, placed
// at the anchor light. It draws a core LocalView, the route's waypoints and segments that fall
// in it, and turns input into requests: a click asks for a waypoint (waypointAtClick), a drag
// asks to move the observation point. It never changes the route itself.
class LocalViewWidget : public MapView {
    Q_OBJECT
  public:
    explicit LocalViewWidget(QWidget* parent = nullptr);

    // Shows `view`; `graph` and `route` (both may be null) place the route's waypoints.
    void showView(const LocalView& view, const InstanceGraph* graph, const Route* route);
    const LocalView& view() const { return view_; }
    // Draws the robot at `robotMapPose` (robot-map coordinates, its estimate) carried into the
    // view through the nearest shown record; hidden when none is within reach or `nullopt`.
    void setRobotPose(const std::optional<Pose2>& robotMapPose);
    // Where the robot is drawn in the view, nothing when hidden.
    std::optional<Pose2> robotInView() const { return robotInView_; }
    // Draws the mission segment being driven, its two ends in robot-map coordinates, each
    // carried into the view like the robot (nothing: none; hidden when an end is out of reach).
    void setActiveSegment(const std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& ends);
    // Where the active segment is drawn in the view, nothing when hidden.
    std::optional<std::pair<QPointF, QPointF>> activeSegmentInView() const { return activeInView_; }
    // Rings the shown lights of these user lights (linked views); empty: none. Kept across
    // showView.
    void setHighlightedLights(const std::vector<std::string>& userLights);
    // The user lights ringed now (those of the highlight that the view shows).
    std::vector<std::string> highlightedLights() const;
    // Returns where the user light `userLight` is drawn, if it is shown.
    std::optional<QPointF> lightPosition(const std::string& userLight) const;

  signals:
    void waypointRequested(waymark::Waypoint waypoint);
    void observationMoveRequested(QPointF centre);

  protected:
    void resizeEvent(QResizeEvent* event) override;

  private:
    void onClicked(QPointF scenePos);

    QGraphicsScene* scene_;
    LocalView view_;
    QRectF shownFrame_;
    // Returns `robotMapPose` carried into the view through the nearest shown record, nothing
    // when no record is within reach.
    std::optional<Pose2> intoView(const Pose2& robotMapPose) const;
    void placeRobot();
    void placeActiveSegment();
    std::optional<Pose2> robotPose_, robotInView_;
    std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> activeEnds_;
    std::optional<std::pair<QPointF, QPointF>> activeInView_;
    QGraphicsItem* active_ = nullptr; // owned by the scene
    void placeHighlights();
    std::vector<std::string> highlight_;
    std::vector<std::pair<std::string, QGraphicsItem*>> rings_; // owned by the scene
    RobotPoseItem* robot_ = nullptr;                            // owned by the scene
};

} // namespace waymark::widgets
