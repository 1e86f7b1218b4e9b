#include "lights_layer_item.hpp"

#include "exposed_area.hpp"
#include "map_items.hpp"

#include <QGraphicsSceneHoverEvent>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>
#include <map>

namespace waymark::widgets {

LightsLayerItem::LightsLayerItem(std::vector<LightMark> lights, QGraphicsItem* parent)
    : QGraphicsItem(parent), lights_(std::move(lights)) {
    setZValue(10);
    setFlag(ItemUsesExtendedStyleOption, true);
    setAcceptHoverEvents(true);
    if (lights_.empty())
        return;
    double x0 = lights_[0].centre.x(), x1 = x0, y0 = lights_[0].centre.y(), y1 = y0;
    for (const auto& l : lights_) {
        x0 = std::min(x0, l.centre.x());
        x1 = std::max(x1, l.centre.x());
        y0 = std::min(y0, l.centre.y());
        y1 = std::max(y1, l.centre.y());
    }
    bounds_ = QRectF(QPointF(x0, y0), QPointF(x1, y1)).adjusted(-kReach, -kReach, kReach, kReach);
    cols_ = static_cast<int>(std::floor((x1 - x0) / kCell)) + 1;
    rows_ = static_cast<int>(std::floor((y1 - y0) / kCell)) + 1;
    cells_.resize(static_cast<size_t>(cols_) * static_cast<size_t>(rows_));
    for (size_t i = 0; i < lights_.size(); ++i) {
        const int c = static_cast<int>((lights_[i].centre.x() - x0) / kCell);
        const int r = static_cast<int>((lights_[i].centre.y() - y0) / kCell);
        cells_[static_cast<size_t>(r * cols_ + c)].push_back(i);
    }
}

QRectF LightsLayerItem::boundingRect() const {
    return bounds_;
}

std::vector<size_t> LightsLayerItem::lightsIn(const QRectF& rect) const {
    std::vector<size_t> out;
    if (lights_.empty())
        return out;
    // A light's cell is that of its centre; its bar and label reach beyond it.
    const QRectF grown = rect.adjusted(-kReach, -kReach, kReach, kReach);
    const double ox = bounds_.left() + kReach, oy = bounds_.top() + kReach;
    const int c0 = std::max(0, static_cast<int>(std::floor((grown.left() - ox) / kCell)));
    const int c1 = std::min(cols_ - 1, static_cast<int>(std::floor((grown.right() - ox) / kCell)));
    const int r0 = std::max(0, static_cast<int>(std::floor((grown.top() - oy) / kCell)));
    const int r1 = std::min(rows_ - 1, static_cast<int>(std::floor((grown.bottom() - oy) / kCell)));
    for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c)
            for (size_t i : cells_[static_cast<size_t>(r * cols_ + c)])
                if (grown.contains(lights_[i].centre))
                    out.push_back(i);
    return out;
}

void LightsLayerItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
    const double lod = option->levelOfDetailFromTransform(painter->worldTransform());
    // Below half a pixel per metre a tube is less than a pixel: thousands of them would only
    // smear the trajectory and cost the frame.
    if (lod < kMinZoom)
        return;
    const std::vector<size_t> shown = lightsIn(visibleItemArea(painter, option));
    std::map<QRgb, QVector<QLineF>> bars; // one drawLines call per colour
    for (size_t i : shown) {
        const LightMark& l = lights_[i];
        const QPointF half(kLength / 2 * std::cos(l.theta), kLength / 2 * std::sin(l.theta));
        bars[l.color.rgba()].append(QLineF(l.centre - half, l.centre + half));
    }
    for (const auto& [rgba, lines] : bars) {
        QPen pen(QColor::fromRgba(rgba), 5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->drawLines(lines);
    }
    // Labels only where they can be read: zoomed out they only overlap.
    if (lod < kLabelZoom)
        return;
    const QTransform world = painter->worldTransform();
    painter->save();
    painter->resetTransform();
    QFont f = painter->font();
    f.setPointSizeF(8.0);
    painter->setFont(f);
    for (size_t i : shown)
        if (!lights_[i].label.isEmpty())
            drawLightLabel(painter, world.map(lights_[i].centre), lights_[i].label,
                           lights_[i].color.darker(170));
    painter->restore();
}

void LightsLayerItem::hoverMoveEvent(QGraphicsSceneHoverEvent* event) {
    const QPointF at = event->pos();
    const QString* best = nullptr;
    double bestDist = kLength; // within a tube length of the cursor
    for (size_t i : lightsIn(QRectF(at, QSizeF(0, 0)))) {
        const double d = std::hypot(lights_[i].centre.x() - at.x(), lights_[i].centre.y() - at.y());
        if (d < bestDist) {
            bestDist = d;
            best = &lights_[i].label;
        }
    }
    setToolTip(best ? *best : QString());
}

} // namespace waymark::widgets
