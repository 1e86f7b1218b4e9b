#pragma once

#include <QColor>
#include <QFont>
#include <QGraphicsItem>
#include <QString>
#include <QTransform>

#include <limits>
#include <optional>
#include <vector>

namespace waymark::widgets {

// One light of a LightsLayerItem: centre and orientation in map coordinates, its colour and
// label (empty for none).
struct LightMark {
    QPointF centre;
    double theta = 0.0;
    QColor color;
    QString label;
};

// Every light of a map drawn by one item, as TrajectoryItem draws the whole trajectory: a map
// of 16k lights as 16k items cost QGraphicsView more per frame than the drawing itself
// (StudioRender/1M). Lights are bucketed in a grid so a frame visits only the exposed cells,
// lines are drawn in one call per colour, and labels only where they can be read and where
// they do not run into each other. Highlighted lights (a linked view's hover or selection)
// are drawn on top.
class LightsLayerItem : public QGraphicsItem {
  public:
    explicit LightsLayerItem(std::vector<LightMark> lights, QGraphicsItem* parent = nullptr);

    size_t lightCount() const { return lights_.size(); }
    // Returns the indices of the lights within kReach of `rect` (map coordinates): those whose
    // bar or label may show in it.
    std::vector<size_t> lightsIn(const QRectF& rect) const;
    // Returns the light whose centre is nearest `scenePos` (scene coordinates) and at most
    // `radius` (item units, metres) from it, the lower index on a tie; none if there is none.
    std::optional<size_t> lightAt(const QPointF& scenePos, double radius) const;

    // Highlights `indices` (indices out of range and repeats dropped, the rest in the given
    // order; empty to clear) and repaints: drawn on top, thicker, in kHighlight with a halo,
    // their labels (from kLabelZoom, as all labels) drawn whatever they overlap.
    void setHighlighted(const std::vector<size_t>& indices);
    // Returns the highlighted lights as setHighlighted() kept them.
    const std::vector<size_t>& highlighted() const { return highlighted_; }

    // Returns the indices, ascending, of the rectangles a greedy declutter keeps: taken by
    // decreasing priority then increasing index, a rectangle is kept unless it intersects
    // (overlaps with a non-empty area) one already kept; one of priority >= `alwaysFrom` is
    // kept whatever it overlaps. A priority missing from `priority` counts as 0; an empty or
    // non-finite rectangle overlaps nothing.
    static std::vector<size_t> declutterLabels(const std::vector<QRectF>& rects,
                                               const std::vector<int>& priority,
                                               int alwaysFrom = std::numeric_limits<int>::max());
    // Returns the indices, ascending, of the lights whose label the last paint() drew (none if
    // it drew no label).
    const std::vector<size_t>& lastDrawnLabels() const { return drawnLabels_; }
    // Returns the device rectangles (painter device pixels) of those labels as the last
    // paint() measured them, one per entry of lastDrawnLabels().
    const std::vector<QRectF>& lastDrawnLabelRects() const { return drawnLabelRects_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    static constexpr double kLength = 1.2; // metres, the tube length of the sample worlds
    // px per metre from which labels are drawn: a building fitted in a third of the window
    // (decluttering keeps the ones that fit)
    static constexpr double kLabelZoom = 2.5;
    static constexpr double kMinZoom = 0.5; // px per metre from which the tubes are drawn
    static constexpr double kCell = 40.0;   // metres, side of a culling cell
    // Metres a bar or a label (60 px at kLabelZoom) reaches from its light's centre.
    static constexpr double kReach = 25.0;
    static constexpr double kPenWidth = 5.0; // px, a bar; a highlighted one is 3 times wider
    static inline const QColor kHighlight{255, 140, 0};
    // Declutter priorities: a highlighted light's label, then one with a crossing tag ('['),
    // then the others.
    static constexpr int kPlainLabel = 0, kCrossingLabel = 1, kHighlightedLabel = 2;

  protected:
    // Keeps the tooltip on the light under the cursor (one item holds every light).
    void hoverMoveEvent(QGraphicsSceneHoverEvent* event) override;

  private:
    // Calls `visit` with the index of each light in the cells that `rect` touches.
    template <typename F> void forEachInCells(const QRectF& rect, F&& visit) const;
    std::optional<size_t> nearest(const QPointF& at, double radius) const; // item coordinates
    // Measures the labels with `font` on `device` unless they were measured so already.
    void measureLabels(const QFont& font, const QPaintDevice* device);
    // Declutters every label for the linear part of `world` unless it is done already.
    void declutterFor(const QTransform& world);

    std::vector<LightMark> lights_;
    QRectF bounds_;
    int cols_ = 0, rows_ = 0;
    std::vector<std::vector<size_t>> cells_; // rows_ * cols_, light indices per cell

    std::vector<size_t> highlighted_;
    std::vector<char> isHighlighted_; // per light

    // Labels, measured once per font and resolution: each one's rectangle in device pixels
    // relative to its light's centre on the device.
    std::vector<size_t> labelled_;   // the lights with a label
    std::vector<QRectF> labelBoxes_; // per light
    QFont labelFont_;
    int labelDpiX_ = 0, labelDpiY_ = 0;
    // The declutter is made for all the labels at once and kept while the zoom (the linear
    // part of the world transform) and the highlights stay: a partial repaint (a strip when
    // panning, the robot marker moving) decides as the full one did.
    bool declutterValid_ = false;
    QTransform declutterLinear_;
    std::vector<char> labelKept_; // per light

    std::vector<size_t> drawnLabels_;
    std::vector<QRectF> drawnLabelRects_;
};

} // namespace waymark::widgets
