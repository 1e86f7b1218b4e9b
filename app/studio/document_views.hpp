#pragma once

#include <QObject>

#include <string>

namespace waymark::widgets {
class LocalViewWidget;
class MapView;
class RobotMapScene;
class UserMapScene;
} // namespace waymark::widgets

namespace waymark::studio {

class ProjectDocument;

// Keeps the user map (its view and scene) and the local view drawn from the project document:
// maps, the current route's waypoints, the mission's jumps, the local view's window, and that
// window's records outlined in the robot map. A new map is fitted; the same map redrawn keeps
// the user's zoom. It only reads the document.
class DocumentViews : public QObject {
    Q_OBJECT
  public:
    DocumentViews(ProjectDocument* doc, widgets::MapView* userView,
                  widgets::UserMapScene* userScene, widgets::LocalViewWidget* localView,
                  widgets::RobotMapScene* robotScene, QObject* parent = nullptr);

    // Draws everything from the document (at start-up).
    void refreshAll();
    // The local view's window in the robot map again (the robot scene was rebuilt, e.g. after
    // the live map of a learning tour).
    void refreshLocalViewOutline();

  private:
    void refreshMaps();
    void refreshRoute();
    void refreshJumps();
    void refreshLocalView();

    ProjectDocument* doc_;
    widgets::MapView* userView_;
    widgets::UserMapScene* userScene_;
    widgets::LocalViewWidget* localView_;
    widgets::RobotMapScene* robotScene_;
    std::string fittedMapId_; // the map the user-map view was last fitted to
};

} // namespace waymark::studio
