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
// user lights lit up. A selection stays lit while the cursor moves: hovering a light shows that
// light instead, and the selection comes back when the cursor leaves it. It only reads the
// document and sets highlights; nothing is edited.
class ViewLinker : public QObject {
    Q_OBJECT
  public:
    ViewLinker(ProjectDocument* doc, widgets::MapView* userView, widgets::UserMapScene* userScene,
               widgets::MapView* robotView, widgets::RobotMapScene* robotScene,
               widgets::LocalViewWidget* localView, QObject* parent = nullptr);

    // Hover: highlights user light `userLight` and all its records (empty: back to the
    // selection).
    void highlightUserLight(const std::string& userLight);
    // Hover: highlights these robot records and the user lights holding them (empty: back to
    // the selection).
    void highlightRecords(const std::vector<std::string>& records);
    // Selects route waypoint `row` of the current route (its light and record); -1: none.
    void highlightWaypoint(int row);
    // Selects mission step `row`: a segment's landmarks, a jump's two records; -1: none.
    void highlightMissionStep(int row);
    // The robot record ids and user light ids lit now.
    const std::vector<std::string>& litRecords() const { return records_; }
    const std::vector<std::string>& litLights() const { return lights_; }

  private:
    // Robot record ids and user light ids.
    struct Highlight {
        std::vector<std::string> records, lights;
    };
    Highlight userLightHighlight(const std::string& userLight) const;
    Highlight recordsHighlight(const std::vector<std::string>& records) const;
    void select(Highlight h);
    void showSelection() { apply(selection_.records, selection_.lights); }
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
    Highlight selection_; // the selected waypoint's or step's, shown when nothing is hovered
};

} // namespace waymark::studio
