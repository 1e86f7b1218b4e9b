#pragma once

#include <QColor>
#include <QGraphicsItem>
#include <QString>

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
// lines are drawn in one call per colour, and labels only where they can be read.
class LightsLayerItem : public QGraphicsItem {
  public:
    explicit LightsLayerItem(std::vector<LightMark> lights, QGraphicsItem* parent = nullptr);

    size_t lightCount() const { return lights_.size(); }
    // Returns the indices of the lights within kReach of `rect` (map coordinates): those whose
    // bar or label may show in it.
    std::vector<size_t> lightsIn(const QRectF& rect) const;

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    static constexpr double kLength = 1.2;    // metres, the tube length of the sample worlds
    static constexpr double kLabelZoom = 4.0; // px per metre from which labels are drawn
    static constexpr double kMinZoom = 0.5;   // px per metre from which the tubes are drawn
    static constexpr double kCell = 40.0;     // metres, side of a culling cell
    // Metres a bar or a label (60 px at kLabelZoom) reaches from its light's centre.
    static constexpr double kReach = 15.0;

  protected:
    // Keeps the tooltip on the light under the cursor (one item holds every light).
    void hoverMoveEvent(QGraphicsSceneHoverEvent* event) override;

  private:
    std::vector<LightMark> lights_;
    QRectF bounds_;
    int cols_ = 0, rows_ = 0;
    std::vector<std::vector<size_t>> cells_; // rows_ * cols_, light indices per cell
};

} // namespace waymark::widgets
