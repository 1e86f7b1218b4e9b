#pragma once

#include <QColor>
#include <QGraphicsItem>
#include <QPointF>

#include <vector>

namespace waymark::widgets {

// One item drawing a whole trajectory (polyline, map coordinates) with level of detail: at each
// scale it draws only the points that land on distinct pixels, so a million-point trajectory
// costs one pass per zoom level and then a short polyline per frame.
class TrajectoryItem : public QGraphicsItem {
  public:
    explicit TrajectoryItem(std::vector<QPointF> points, QGraphicsItem* parent = nullptr);

    void setColor(const QColor& color);
    void setPenWidth(double pixels);
    size_t pointCount() const { return points_.size(); }
    // Returns the points drawn at `pixelsPerMetre` (exposed for tests and benchmarks).
    const std::vector<QPointF>& decimated(double pixelsPerMetre) const;

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

  private:
    std::vector<QPointF> points_;
    QRectF bounds_;
    QColor color_{90, 90, 90};
    double penWidth_ = 1.5;
    mutable int cachedLevel_ = -1000;
    mutable std::vector<QPointF> cache_;
    mutable std::vector<QRectF> blockBounds_; // of cache_, kBlock segments each
    static constexpr size_t kBlock = 512;
};

} // namespace waymark::widgets
