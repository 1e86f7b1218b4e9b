#pragma once

#include "topo/topo_map.hpp"
#include "topo/topo_mission.hpp"

#include <QDockWidget>
#include <QPointF>
#include <QString>

#include <optional>
#include <string>
#include <utility>
#include <vector>

class QAction;
class QLabel;
class QPushButton;

namespace waymark::widgets {
class TopoBeliefBars;
class TopoMapView;
} // namespace waymark::widgets

class QUndoStack;

namespace waymark::studio {

class ProjectDocument;

// The topological map dock (topo modality): the project's topological map in a view, the live
// belief as bars, a destination picked by clicking a branch and sent with "Send the robot
// here", and node names given by double-clicking a node. The map is the project document's
// (saved in the .waymark file, renames undone with every other edit); "Save map…" exports it
// as a map file. It owns its open and save actions; the main window only places them.
class TopoMapDock : public QDockWidget {
    Q_OBJECT
  public:
    explicit TopoMapDock(ProjectDocument* doc, QWidget* parent = nullptr);

    // Loads a waymark-topo-map file into the project (one undo step); on failure reports the
    // error through message() and changes nothing. Returns whether it loaded.
    bool openTopoMap(const QString& path);
    // Exports the project's topological map with its names to `path` atomically; on failure
    // reports the error through message(). Returns whether it wrote.
    bool saveTopoMap(const QString& path);
    // Makes `map` with id `mapId` (from the robot or a file; `origin` names it in the title)
    // the project's topological map, one undo step, and shows the dock.
    void showTopoMap(const TopoMap& map, const QString& mapId, const QString& origin);
    // Names node `node` `name` (trimmed; empty clears the name) as one undo step of the
    // project. Refused with a message when the name is another node's label. Returns whether
    // it was renamed.
    bool renameNode(int node, const QString& name);

    // The robot's state on the map, nothing when unknown.
    void setRobotState(const std::optional<TopoState>& state);
    // The localisation belief: one value per candidate state.
    void setBeliefs(const std::vector<std::pair<TopoState, double>>& beliefs);
    // Returns "from→to" for state `s` (labels; "?" for an open end).
    static QString stateLabel(const TopoMap& map, const TopoState& s);

    bool hasMap() const;
    // The project's topological map (an empty one when it has none).
    const TopoMap& topoMap() const;
    QString mapId() const;
    QString filePath() const { return path_; }
    // The project's undo stack, where renames go.
    QUndoStack* undoStack() const;
    // The destination picked last, as it will be sent (labels the robot knows), if any.
    const std::optional<TopoPlace>& destination() const { return destination_; }
    // File → Open topological map…: asks for a file, then openTopoMap.
    QAction* openAction() const { return openAction_; }
    // File → Export → Topological map…: asks for a file, then saveTopoMap.
    QAction* saveAction() const { return saveAction_; }
    widgets::TopoMapView* view() const { return view_; }
    widgets::TopoBeliefBars* beliefBars() const { return bars_; }
    QLabel* legend() const { return legend_; }
    QPushButton* sendButton() const { return send_; }

  signals:
    // A status line for the window (errors stay until replaced).
    void message(const QString& text, bool error);
    // "Send the robot here": a topological mission on map `mapId` to `distance` m from node
    // `node` toward node `toward`.
    void destinationRequested(const QString& mapId, const QString& node, const QString& toward,
                              double distance);

  private:
    void onPlaceClicked(const QString& node, const QString& toward, double distance,
                        QPointF scenePos);
    void onRenameRequested(int node);
    // Redraws from the document; the view is fitted when another map (id) came in.
    void onDocumentChanged();
    void refresh(bool fit);
    void updateTitle();

    ProjectDocument* doc_;
    QString path_;    // the map file opened or saved last
    QString shownId_; // the id of the map drawn, to fit the view only for a new map
    std::optional<TopoState> robot_;
    std::optional<TopoPlace> destination_;
    widgets::TopoMapView* view_;
    widgets::TopoBeliefBars* bars_;
    QLabel* legend_;
    QPushButton* send_;
    QAction *openAction_, *saveAction_;
};

} // namespace waymark::studio
