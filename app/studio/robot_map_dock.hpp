#pragma once

#include <QDockWidget>
#include <QPointF>
#include <QString>

#include <string>

class QLabel;
class QListWidget;
class QPushButton;
class QTableView;

namespace waymark {
struct RobotMap;
}

namespace waymark::widgets {
class MapView;
class MissionStepsModel;
class RobotMapScene;
} // namespace waymark::widgets

namespace waymark::studio {

class ProjectDocument;

// The robot map dock: the distorted robot map with the converted mission drawn on it and the
// robot's live pose, the mission's steps, and the loop-pair tool of the map's view (two clicks
// on records of one physical light close a loop; a pair can be removed). It follows the
// document by itself; every pair added or removed is the document's undoable edit.
class RobotMapDock : public QDockWidget {
    Q_OBJECT
  public:
    explicit RobotMapDock(ProjectDocument* doc, QWidget* parent = nullptr);

    // Starts the loop-pair tool: the next two clicks on light records in the view name a pair.
    void startPickingPair();
    bool pickingPair() const { return picking_; }
    widgets::MapView* view() const { return view_; }
    // Shows `live`, the map being learned (it must outlive the call's effect: the scene keeps a
    // pointer until the next refresh); `fit` refits the view (a new light). The document's map
    // comes back with the next maps change.
    void showLiveMap(const RobotMap& live, bool fit);
    // Shows the document's robot map and mission again (after a live preview).
    void showDocumentMap();
    widgets::RobotMapScene* scene() const { return scene_; }
    QListWidget* pairList() const { return pairs_; }
    QTableView* stepsTable() const { return steps_; }
    QPushButton* pickPairButton() const { return pick_; }
    QPushButton* removePairButton() const { return remove_; }

  signals:
    // A status line for the window (errors stay until replaced).
    void message(const QString& text, bool error);

  private:
    std::string fittedMapId_; // the robot map the view was last fitted to
    void refreshMaps();
    void refreshMission();
    void onClicked(QPointF point);

    ProjectDocument* doc_;
    widgets::RobotMapScene* scene_;
    widgets::MapView* view_;
    widgets::MissionStepsModel* stepsModel_;
    QTableView* steps_;
    QListWidget* pairs_;
    QLabel* health_; // route health of the converted mission: warnings, or its longest gap
    QPushButton* pick_;
    QPushButton* remove_;
    bool picking_ = false;
    QString first_; // the pair's first record, once clicked
};

} // namespace waymark::studio
