#pragma once

#include "topo/topo_map.hpp"

#include <QColor>
#include <QGraphicsItem>
#include <QPainterPath>
#include <QPointF>
#include <QString>

#include <vector>

namespace waymark::widgets {

// Returns the unit vector of port direction `port` (0 = +x, counter-clockwise) in map axes.
QPointF topoPortDirection(int port);

// Returns where branch `b` of `map` is drawn, in map coordinates: a cubic curve that leaves
// each end's node along that end's port (so a loop back into the same node and two branches
// between one pair of nodes stay apart). For a stub (one open end) a straight line of
// `stubLength` m from its node along its port. Empty for an unused branch.
QPainterPath topoBranchPath(const TopoMap& map, int b, double stubLength);

// A junction: a disc with one spoke per outlet (in pixels, drawn upright whatever the zoom)
// and its label beside it.
class TopoNodeItem : public QGraphicsItem {
  public:
    TopoNodeItem(const TopoMap& map, int node, QGraphicsItem* parent = nullptr);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    int node() const { return node_; }
    // The text drawn beside the disc: "label · Yk" (see topo_map_view.hpp for k).
    const QString& label() const { return label_; }

    static constexpr double kRadius = 7.0; // pixels
    static constexpr double kSpoke = 15.0; // pixels from the centre
    static constexpr double kHitPx = 10.0; // a click this close picks the node
  private:
    int node_;
    std::vector<int> ports_; // directions with an outlet
    QString label_;
    QRectF labelBox_; // pixels, in the quarter with the fewest spokes around it
};

// An explored branch: its curve (cosmetic pen, map coordinates) and its length label in the
// middle ("12.0 m", "? m" before a complete drive).
class TopoBranchItem : public QGraphicsPathItem {
  public:
    TopoBranchItem(const QPainterPath& path, int branch, double length,
                   QGraphicsItem* parent = nullptr);
    int branch() const { return branch_; }
    const QString& lengthText() const { return lengthText_; }

  private:
    int branch_;
    QString lengthText_;
};

// An unexplored stub: a dashed line from its node ending in a "?".
class TopoStubItem : public QGraphicsPathItem {
  public:
    TopoStubItem(const QPainterPath& path, int branch, QGraphicsItem* parent = nullptr);
    int branch() const { return branch_; }

  private:
    int branch_;
};

// The robot's state on the graph: an arrow (pixels) at `at`, pointing along `direction` (map
// axes).
class TopoRobotItem : public QGraphicsItem {
  public:
    explicit TopoRobotItem(QGraphicsItem* parent = nullptr);
    // Places the arrow at `at` pointing along `direction` (map axes).
    void place(const QPointF& at, const QPointF& direction);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

  private:
    double angle_ = 0.0; // radians, map axes
};

// The destination picked by a click: a ring with a flag (pixels).
class TopoDestinationItem : public QGraphicsItem {
  public:
    explicit TopoDestinationItem(QGraphicsItem* parent = nullptr);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
};

} // namespace waymark::widgets
