#pragma once

#include "map_view.hpp"

#include "topo/topo_map.hpp"

#include <QPointF>
#include <QString>

#include <optional>
#include <vector>

class QGraphicsRectItem;

namespace waymark::widgets {

class TopoBranchItem;
class TopoDestinationItem;
class TopoNodeItem;
class TopoRobotItem;
class TopoStubItem;

// The topological map (topo modality) in a map view: each node at its sketch position as a
// glyph with one spoke per outlet and "label · Yk" beside it, k the corridor type seen
// arriving with heading 0 (+x; the file's type_from_d0); explored branches as curves leaving
// each node by their port with their length in the middle; unexplored stubs as dashed lines
// ending in "?"; the robot's state as an arrow on its branch. It only draws and reports
// clicks: a click on a branch is a place, a double click on a node asks for a new name.
class TopoMapView : public MapView {
    Q_OBJECT
  public:
    explicit TopoMapView(QWidget* parent = nullptr);

    // Draws `map` (copied), fitting the view to it when `fit` (a new map; a rename keeps the
    // zoom); clears the destination mark, keeps the robot's state when it still names a branch
    // of the map.
    void setMap(const TopoMap& map, bool fit = true);
    // Draws the robot on branch `state.branch` heading for its end `state.toward`; nothing
    // hides it.
    void setRobotState(const std::optional<TopoState>& state);
    // Marks the destination at `scenePos` (map coordinates), nothing to clear it.
    void setDestinationMark(const std::optional<QPointF>& scenePos);

    const TopoMap& map() const { return map_; }
    // Length in m of the dashed stubs (and the size of a loop into one node), from the map's
    // scale.
    double stubLength() const { return stubLength_; }
    // The items of each layer, for tests and owners.
    const std::vector<TopoNodeItem*>& nodeItems() const { return nodes_; }
    const std::vector<TopoBranchItem*>& branchItems() const { return branches_; }
    const std::vector<TopoStubItem*>& stubItems() const { return stubs_; }
    TopoRobotItem* robotItem() const { return robot_; }
    TopoDestinationItem* destinationItem() const { return destination_; }

    // Returns the node drawn within TopoNodeItem::kHitPx pixels of `scenePos`, -1 when none.
    int nodeAt(const QPointF& scenePos) const;
    // Returns the explored branch drawn within a few pixels of `scenePos`, -1 when none.
    int branchAt(const QPointF& scenePos) const;

  signals:
    // A click on an explored branch: the place `distance` m from node `node` toward node
    // `toward` (labels), measured from the nearer end along the branch's length (its drawn
    // length when not measured yet), clamped to [0, length]; `scenePos` is the click's
    // projection onto the branch.
    void placeClicked(const QString& node, const QString& toward, double distance,
                      QPointF scenePos);
    // A double click on node `node`: the owner may ask for a new name.
    void renameRequested(int node);

  protected:
    void mouseDoubleClickEvent(QMouseEvent* event) override;

  private:
    void onClicked(QPointF scenePos);
    void rebuild(bool fit);
    void placeRobot();

    TopoMap map_;
    double stubLength_ = 2.0;
    std::optional<TopoState> robotState_;
    std::vector<TopoNodeItem*> nodes_;
    std::vector<TopoBranchItem*> branches_;
    std::vector<TopoStubItem*> stubs_;
    QGraphicsRectItem* extent_ = nullptr; // invisible: keeps node labels inside a fit
    TopoRobotItem* robot_ = nullptr;
    TopoDestinationItem* destination_ = nullptr;
};

} // namespace waymark::widgets
