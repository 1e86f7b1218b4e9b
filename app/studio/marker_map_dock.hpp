#pragma once

#include "geometry/pose2.hpp"
#include "markers/marker_map.hpp"

#include <Eigen/Core>
#include <QDockWidget>

#include <optional>
#include <string>
#include <vector>

class QAction;
class QLabel;
class QPushButton;

namespace waymark::widgets {
class MapView;
class MarkerMapScene;
} // namespace waymark::widgets

namespace waymark::studio {

class ProjectDocument;

// The marker map dock (markers modality): a learned marker map file shown in a map view with
// a legend, and a destination picked by clicking, with the planned observation-point path to
// it. The map is the project document's (saved in the .waymark file; opening or receiving one
// is an undoable edit). It owns its "Open marker map…" action; the main window only places both.
class MarkerMapDock : public QDockWidget {
    Q_OBJECT
  public:
    explicit MarkerMapDock(ProjectDocument* doc, QWidget* parent = nullptr);
    ~MarkerMapDock() override;

    // Loads a waymark-marker-map file into the document (one undo step) and shows it; on failure
    // reports the error through message() and changes nothing. Returns whether it loaded.
    bool openMarkerMap(const QString& path);
    // Makes `map` the document's marker map (one undo step) and shows it; `origin` names it in
    // the title.
    void showMarkerMap(MarkerMap map, const QString& origin);
    // File → Open marker map…: asks for a file, then openMarkerMap.
    QAction* openAction() const { return openAction_; }

    // Sets the destination (in map `mapIndex`'s frame) and plans the path to it: from the
    // robot when its pose is known in that map, otherwise from the map's first observation
    // point. Returns whether a path was found.
    bool setDestination(int mapIndex, const Eigen::Vector2d& destination);
    // The robot's pose in map `mapIndex`'s frame (live pose), or nothing when unknown.
    void setRobotPose(const std::optional<Pose2>& pose, int mapIndex = 0);

    // The robot's telemetry pose: drawn in the map of the last destination sent (a markers
    // robot reports its pose in that global map's frame); ignored before one was sent.
    void setLivePose(const Pose2& pose);

    // The shown map (the document's), or null when the project has none.
    const MarkerMap* markerMap() const;
    QString filePath() const { return path_; }
    // The observation points of the last planned path, in order (empty without a plan).
    const std::vector<std::string>& plannedPoints() const { return planned_; }
    widgets::MapView* view() const { return view_; }
    widgets::MarkerMapScene* scene() const { return scene_; }
    QLabel* legend() const { return legend_; }

  signals:
    // A status line for the window (errors stay until replaced).
    void message(const QString& text, bool error);
    // "Send the robot here": a destination mission to global map `globalMapId` (its id).
    void destinationRequested(int globalMapId, const Eigen::Vector2d& destination);

  private:
    void refreshLegend();
    void onClicked(QPointF scenePos);
    // The document's marker map changed (an edit, its undo or redo, a project opened): redraw.
    void onMarkerMapChanged();

    ProjectDocument* doc_;
    QString path_;
    std::optional<Pose2> robot_;
    int robotMap_ = 0;
    std::vector<std::string> planned_;
    std::optional<std::pair<int, Eigen::Vector2d>> destination_; // map index, point
    QPushButton* send_;
    std::optional<int> missionMap_; // map index of the destination last sent
    widgets::MarkerMapScene* scene_;
    widgets::MapView* view_;
    QLabel* legend_;
    QAction* openAction_;
};

} // namespace waymark::studio
