#pragma once

#include "project_file.hpp"
#include "route/instance_graph.hpp"
#include "route/local_view.hpp"
#include "route/route_health.hpp"

#include <QObject>
#include <QPointF>
#include <QSizeF>
#include <QString>
#include <QUndoStack>

#include <memory>
#include <optional>

namespace waymark::studio {

// What undo commands swap: the edited parts of a project. Maps are shared, so a snapshot is
// cheap; a command holds the state before and after its edit.
struct EditState {
    std::shared_ptr<const RobotMap> robot;
    std::shared_ptr<const UserMap> user;
    std::vector<CyclePair> loop_pairs;
    std::vector<Route> routes;
    int current_route = 0;
    std::shared_ptr<const MarkerMap> marker; // the markers modality's map, beside the lights maps
    std::string marker_origin;               // where it came from, for the dock's title
    std::shared_ptr<const ProjectTopoMap> topo; // the topological modality's map, its names
    std::string topo_origin;                    // where it came from, for the dock's title
    std::vector<ProjectRobot> robots;           // the Robots dock's robots
};

// The open project: robot map, user map, loop pairs, routes and view settings, with its file,
// its undo stack and what is derived from it (instance graph, local view, converted mission).
// Views read it and request edits; every edit goes through the undo stack (undo_commands.hpp).
class ProjectDocument : public QObject {
    Q_OBJECT
  public:
    explicit ProjectDocument(QObject* parent = nullptr);
    ~ProjectDocument() override;

    // --- File.
    void newProject();
    // Loads `path`; on any error returns false with one clear message and changes nothing.
    bool open(const QString& path, QString* error);
    // Writes the project atomically (QSaveFile) and marks it clean.
    bool save(const QString& path, QString* error);
    // Writes the user map, its corridors and the routes as GeoJSON (File → Export), atomically;
    // nothing is written without a user map.
    bool exportGeoJson(const QString& path, QString* error) const;
    QString filePath() const { return path_; }
    bool isModified() const { return !undo_.isClean(); }
    QUndoStack* undoStack() { return &undo_; }

    // --- Data.
    const EditState& state() const { return state_; }
    const RobotMap* robotMap() const { return state_.robot.get(); }
    const UserMap* userMap() const { return state_.user.get(); }
    const InstanceGraph* graph() const { return graph_.get(); }
    const std::vector<Route>& routes() const { return state_.routes; }
    int currentRouteIndex() const { return state_.current_route; }
    const Route* currentRoute() const;
    const ViewSettings& view() const { return view_; }
    // The marker map (markers modality), null when the project has none.
    const MarkerMap* markerMap() const { return state_.marker.get(); }
    const std::string& markerMapOrigin() const { return state_.marker_origin; }
    // The topological map (topo modality) with its names, null when the project has none.
    const ProjectTopoMap* topoMap() const { return state_.topo.get(); }
    const std::string& topoMapOrigin() const { return state_.topo_origin; }

    // --- Derived.
    const LocalView& localView() const { return localView_; }
    // The current route converted to a mission, or nothing with conversionError() saying why.
    const std::optional<Mission>& mission() const { return mission_; }
    // The converted mission's route health (stretches without a mapped light, default limit
    // 10 m), nothing without a mission.
    const std::optional<RouteHealth>& routeHealth() const { return health_; }
    const QString& conversionError() const { return conversionError_; }
    // Where a waypoint falls on the user map (the centre of its fuzzy point).
    std::optional<QPointF> waypointOnUserMap(const Waypoint& waypoint) const;
    // Returns a robot-map pose carried onto the user map near the nearest light record.
    std::optional<Pose2> robotPoseOnUserMap(const Pose2& robotPose) const;
    // Returns the robot-map light record nearest `point` (robot-map coordinates) within
    // `maxDistance`, or an empty string.
    std::string nearestRecord(const QPointF& point, double maxDistance = 3.0) const;

    // Returns the user map for `robot` with the crossing cycles plus `pairs` closed.
    // Throws std::invalid_argument for a bad pair.
    static UserMap computeUserMap(const RobotMap& robot, const std::vector<CyclePair>& pairs);

    const std::vector<ProjectRobot>& robots() const { return state_.robots; }

    // --- Edits (each pushes one undo command; nothing happens for an invalid request).
    void addWaypoint(const Waypoint& waypoint);
    void setWaypointOffset(int row, const Eigen::Vector2d& offset);
    void deleteWaypoint(int row);
    void moveWaypoint(int from, int to);
    void renameRoute(const QString& name);
    void addRoute(const QString& name);
    // Adds a robot to the Robots dock (refused: an empty name or host, a name already used).
    void addRobot(const ProjectRobot& robot);
    // Removes robot `index` of robots().
    void removeRobot(int index);
    void deleteRoute(int index);
    // Returns false with `error` set when the pair is refused (not two records of the map).
    bool addLoopPair(const CyclePair& pair, QString* error);
    void removeLoopPair(int index);
    // Replaces the maps with a newly learned robot map (user map computed from its crossings).
    void setLearnedMap(const RobotMap& robot);
    // Replaces the marker map (opened from a file or learned by the robot); `origin` names it.
    void setMarkerMap(const MarkerMap& map, const std::string& origin);
    // Replaces the topological map (from a file or the robot) with id `mapId`; the robot knows
    // its nodes by the labels they have now. `origin` names it.
    void setTopoMap(const TopoMap& map, const std::string& mapId, const std::string& origin);
    // Names node `node` of the topological map `name` (trimmed; empty clears it) as one undo
    // step. Returns false, with `error` set, when the name is another node's label; false
    // without one when there is nothing to change.
    bool renameTopoNode(int node, const QString& name, QString* error);

    // --- Not edits: selection and navigation.
    void setCurrentRoute(int index);
    // Moves the local view's observation point (user-map coordinates).
    void setObservationPoint(const QPointF& centre);
    void setViewHalfSize(const QSizeF& halfSize);

    // For undo commands: installs `state`, rebuilding what derives from it, and notifies.
    void applyState(const EditState& state);

  signals:
    void mapsChanged(); // robot map, user map or loop pairs; everything else refreshes too
    void markerMapChanged();
    void robotsChanged(); // the robots of the Robots dock
    void topoMapChanged();
    void routesChanged(); // the routes or the current route
    void missionChanged();
    void localViewChanged();
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);

  private:
    void rebuildDerived(bool mapsChanged);
    void recomputeLocalView();
    void recomputeMission();
    void push(class QUndoCommand* command);

    EditState state_;
    ViewSettings view_;
    std::unique_ptr<InstanceGraph> graph_;
    LocalView localView_;
    std::optional<Mission> mission_;
    std::optional<RouteHealth> health_;
    QString conversionError_;
    QString path_;
    QUndoStack undo_;
};

} // namespace waymark::studio
