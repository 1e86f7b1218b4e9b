#pragma once

#include "topo/topo_map.hpp"
#include "topo/topo_mission.hpp"

#include <QDockWidget>
#include <QPointF>
#include <QString>
#include <QUndoStack>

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

namespace waymark::studio {

// The topological map dock (topo modality): the map in a view, the live belief as bars, a
// destination picked by clicking a branch and sent with "Send the robot here", and node names
// given by double-clicking a node. The map is the dock's copy, not the project's: names are
// kept by saving the map file ("Save map…"); renames are undoable on the dock's own stack.
// It owns its open and save actions; the main window only places them.
class TopoMapDock : public QDockWidget {
    Q_OBJECT
  public:
    explicit TopoMapDock(QWidget* parent = nullptr);
    ~TopoMapDock() override;

    // Loads a waymark-topo-map file and shows it; on failure reports the error through
    // message() and changes nothing. Returns whether it loaded.
    bool openTopoMap(const QString& path);
    // Writes the shown map with its names to `path` atomically; on failure reports the error
    // through message(). Returns whether it wrote.
    bool saveTopoMap(const QString& path);
    // Shows `map` with id `mapId` (from the robot or a file; `origin` names it in the title),
    // replacing the shown one and its undo history.
    void showTopoMap(const TopoMap& map, const QString& mapId, const QString& origin);
    // Names node `node` `name` (trimmed; empty clears the name) as one undo step. Refused with
    // a message when the name is another node's label. Returns whether it was renamed.
    bool renameNode(int node, const QString& name);
    // For RenameTopoNodeCommand: sets the name of node `node` and redraws.
    void applyNodeName(int node, const std::string& name);

    // The robot's state on the map, nothing when unknown.
    void setRobotState(const std::optional<TopoState>& state);
    // The localisation belief: one value per candidate state.
    void setBeliefs(const std::vector<std::pair<TopoState, double>>& beliefs);
    // Returns "from→to" for state `s` (labels; "?" for an open end).
    static QString stateLabel(const TopoMap& map, const TopoState& s);

    bool hasMap() const { return hasMap_; }
    const TopoMap& topoMap() const { return map_; }
    QString mapId() const { return mapId_; }
    QString filePath() const { return path_; }
    QUndoStack* undoStack() { return &undo_; }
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
    void refresh(bool fit);
    void updateTitle();

    TopoMap map_;
    bool hasMap_ = false;
    QString mapId_, origin_, path_;
    // The labels as the map came (robot or file): the robot resolves mission places by those,
    // it does not know names given here since.
    std::vector<std::string> missionLabels_;
    std::optional<TopoState> robot_;
    std::optional<TopoPlace> destination_;
    QUndoStack undo_;
    widgets::TopoMapView* view_;
    widgets::TopoBeliefBars* bars_;
    QLabel* legend_;
    QPushButton *send_, *undoButton_, *redoButton_;
    QAction *openAction_, *saveAction_;
};

} // namespace waymark::studio
