#include "trajectory_item.hpp"

#include "exposed_area.hpp"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <cmath>

namespace waymark::widgets {

TrajectoryItem::TrajectoryItem(std::vector<QPointF> points, QGraphicsItem* parent)
    : QGraphicsItem(parent), points_(std::move(points)) {
    if (!points_.empty()) {
        double x0 = points_[0].x(), x1 = x0, y0 = points_[0].y(), y1 = y0;
        for (const QPointF& p : points_) {
            x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
            y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
        }
        bounds_ = QRectF(QPointF(x0, y0), QPointF(x1, y1));
    }
    setFlag(ItemUsesExtendedStyleOption, true);
}

void TrajectoryItem::setColor(const QColor& color) {
    color_ = color;
    update();
}

void TrajectoryItem::setPenWidth(double pixels) {
    penWidth_ = pixels;
    update();
}

QRectF TrajectoryItem::boundingRect() const {
    // A little slack for the pen; the exact amount depends on the zoom.
    return bounds_.adjusted(-0.5, -0.5, 0.5, 0.5);
}

const std::vector<QPointF>& TrajectoryItem::decimated(double pixelsPerMetre) const {
    // Cache per power-of-two zoom level; the grid is half a pixel at the finest scale of it.
    const int level = static_cast<int>(std::floor(std::log2(std::max(pixelsPerMetre, 1e-9))));
    if (level == cachedLevel_)
        return cache_;
    cachedLevel_ = level;
    cache_.clear();
    const double cell = 0.5 / std::ldexp(1.0, level + 1); // metres per half pixel
    if (points_.empty())
        return cache_;
    cache_.push_back(points_.front());
    QPointF last = points_.front();
    for (size_t i = 1; i + 1 < points_.size(); ++i) {
        const QPointF& p = points_[i];
        if (std::abs(p.x() - last.x()) < cell && std::abs(p.y() - last.y()) < cell)
            continue;
        cache_.push_back(p);
        last = p;
    }
    if (points_.size() > 1)
        cache_.push_back(points_.back());
    // Bounds of consecutive blocks (sharing their end point) let paint() skip off-screen runs
    // without touching every point: a deep zoom keeps nearly all of a million points.
    blockBounds_.clear();
    for (size_t b = 0; b + 1 < cache_.size(); b += kBlock) {
        const size_t end = std::min(cache_.size() - 1, b + kBlock);
        double x0 = cache_[b].x(), x1 = x0, y0 = cache_[b].y(), y1 = y0;
        for (size_t i = b + 1; i <= end; ++i) {
            x0 = std::min(x0, cache_[i].x()), x1 = std::max(x1, cache_[i].x());
            y0 = std::min(y0, cache_[i].y()), y1 = std::max(y1, cache_[i].y());
        }
        blockBounds_.push_back(QRectF(QPointF(x0, y0), QPointF(x1, y1)));
    }
    return cache_;
}

void TrajectoryItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
    const double lod = option->levelOfDetailFromTransform(painter->worldTransform());
    const std::vector<QPointF>& pts = decimated(lod);
    if (pts.size() < 2)
        return;
    QPen pen(color_, penWidth_);
    pen.setCosmetic(true);
    pen.setCapStyle(Qt::RoundCap);
    pen.setJoinStyle(Qt::RoundJoin);
    painter->setPen(pen);
    painter->setBrush(Qt::NoBrush);
    // Draw only the runs that touch the exposed area, clipped to what the device shows:
    // QGraphicsView::render() exposes the whole item, and rasterising a million off-screen
    // segments at a deep zoom costs a second per frame.
    QRectF exposed = visibleItemArea(painter, option);
    const double slack = lod > 0 ? 2.0 / lod : 1.0; // two pixels, in item units
    exposed.adjust(-slack, -slack, slack, slack);
    size_t runStart = 0;
    bool inRun = false;
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
        if (i % kBlock == 0 && !inRun) {
            const QRectF& block = blockBounds_[i / kBlock];
            if (!exposed.intersects(block.adjusted(-1e-6, -1e-6, 1e-6, 1e-6))) {
                i += kBlock - 1; // the whole block is off screen
                continue;
            }
        }
        const QRectF seg = QRectF(pts[i], pts[i + 1]).normalized();
        const bool visible = exposed.intersects(seg.adjusted(-1e-6, -1e-6, 1e-6, 1e-6));
        if (visible && !inRun)
            runStart = i, inRun = true;
        if (!visible && inRun) {
            painter->drawPolyline(pts.data() + runStart, static_cast<int>(i - runStart + 1));
            inRun = false;
        }
    }
    if (inRun)
        painter->drawPolyline(pts.data() + runStart, static_cast<int>(pts.size() - runStart));
}

} // namespace waymark::widgets
