#pragma once

#include <QObject>
#include <QPointF>

#include <string>
#include <vector>

namespace waymark::widgets {
class LocalViewWidget;
class MapView;
class RobotMapScene;
class UserMapScene;
} // namespace waymark::widgets

namespace waymark::studio {

class ProjectDocument;

// Links the robot map, the user map and the local view: hovering a user light lights up its records
// in the robot map, hovering a record lights up its user light (and the light's other records); a
// selected waypoint or mission step lights up its lights in both; the local view rings the
// user lights lit up. It only reads the document
// and sets highlights; nothing is edited.
class ViewLinker : public QObject {
    Q_OBJECT
  public:
    ViewLinker(ProjectDocument* doc, widgets::MapView* userView, widgets::UserMapScene* userScene,
               widgets::MapView* robotView, widgets::RobotMapScene* robotScene,
               widgets::LocalViewWidget* localView, QObject* parent = nullptr);

    // Highlights user light `userLight` and all its records (empty: clears both maps).
    void highlightUserLight(const std::string& userLight);
    // Highlights these robot records and the user lights holding them.
    void highlightRecords(const std::vector<std::string>& records);
    // Highlights route waypoint `row` of the current route (its light and record).
    void highlightWaypoint(int row);
    // Highlights mission step `row`: a segment's landmarks, a jump's two records.
    void highlightMissionStep(int row);

  private:
    void onUserHover(QPointF p);
    void onRobotHover(QPointF p);
    // Applies the highlight: robot record ids and user light ids.
    void apply(const std::vector<std::string>& records, const std::vector<std::string>& lights);

    ProjectDocument* doc_;
    widgets::MapView* userView_;
    widgets::UserMapScene* userScene_;
    widgets::MapView* robotView_;
    widgets::RobotMapScene* robotScene_;
    widgets::LocalViewWidget* localView_;
    // The highlight last applied (until the maps change).
    std::vector<std::string> records_, lights_;
    bool applied_ = false;
};

} // namespace waymark::studio
