#include "lights_layer_item.hpp"

#include "exposed_area.hpp"
#include "map_items.hpp"

#include <QFontMetricsF>
#include <QGraphicsSceneHoverEvent>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <unordered_map>

namespace waymark::widgets {

namespace {

// Returns floor(v) clamped to [lo, hi] (lo for NaN), as an integer: far-off coordinates do
// not overflow.
std::int64_t clampedFloor(double v, double lo, double hi) {
    if (std::isnan(v))
        return static_cast<std::int64_t>(lo);
    return static_cast<std::int64_t>(std::clamp(std::floor(v), lo, hi));
}

// Returns the rectangle drawLightLabel() fills for `label` drawn at (0, 0), in device pixels:
// the id on a baseline 6 px above the point and 5 px right of it, a crossing tag (" [C]") on
// one 11 px higher. Keep in step with drawLightLabel() (map_items.cpp).
QRectF labelBox(const QString& label, const QFontMetricsF& fm) {
    const double ascent = fm.ascent(), descent = fm.descent();
    const int tag = label.indexOf(QStringLiteral(" ["));
    if (tag > 0) {
        const double width = std::max(fm.horizontalAdvance(label.left(tag)),
                                      fm.horizontalAdvance(label.mid(tag + 1)));
        return QRectF(5, -17 - ascent, width, 11 + ascent + descent);
    }
    return QRectF(5, -6 - ascent, fm.horizontalAdvance(label), ascent + descent);
}

} // namespace

LightsLayerItem::LightsLayerItem(std::vector<LightMark> lights, QGraphicsItem* parent)
    : QGraphicsItem(parent), lights_(std::move(lights)), isHighlighted_(lights_.size(), 0),
      labelKept_(lights_.size(), 0) {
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
        if (!lights_[i].label.isEmpty())
            labelled_.push_back(i);
    }
}

QRectF LightsLayerItem::boundingRect() const {
    return bounds_;
}

template <typename F> void LightsLayerItem::forEachInCells(const QRectF& rect, F&& visit) const {
    if (lights_.empty())
        return;
    const double ox = bounds_.left() + kReach, oy = bounds_.top() + kReach;
    const double lastCol = cols_ - 1, lastRow = rows_ - 1;
    const auto c0 = clampedFloor((rect.left() - ox) / kCell, 0, lastCol + 1);
    const auto c1 = clampedFloor((rect.right() - ox) / kCell, -1, lastCol);
    const auto r0 = clampedFloor((rect.top() - oy) / kCell, 0, lastRow + 1);
    const auto r1 = clampedFloor((rect.bottom() - oy) / kCell, -1, lastRow);
    for (auto r = r0; r <= r1; ++r)
        for (auto c = c0; c <= c1; ++c)
            for (size_t i : cells_[static_cast<size_t>(r * cols_ + c)])
                visit(i);
}

std::vector<size_t> LightsLayerItem::lightsIn(const QRectF& rect) const {
    std::vector<size_t> out;
    // A light's cell is that of its centre; its bar and label reach beyond it.
    const QRectF grown = rect.adjusted(-kReach, -kReach, kReach, kReach);
    forEachInCells(grown, [&](size_t i) {
        if (grown.contains(lights_[i].centre))
            out.push_back(i);
    });
    return out;
}

std::optional<size_t> LightsLayerItem::nearest(const QPointF& at, double radius) const {
    std::optional<size_t> best;
    if (!(radius >= 0)) // negative or NaN
        return best;
    double bestDist = radius;
    forEachInCells(QRectF(at.x() - radius, at.y() - radius, 2 * radius, 2 * radius), [&](size_t i) {
        const double d = std::hypot(lights_[i].centre.x() - at.x(), lights_[i].centre.y() - at.y());
        if (d > radius)
            return;
        if (!best || d < bestDist || (d == bestDist && i < *best)) {
            best = i;
            bestDist = d;
        }
    });
    return best;
}

std::optional<size_t> LightsLayerItem::lightAt(const QPointF& scenePos, double radius) const {
    return nearest(mapFromScene(scenePos), radius);
}

void LightsLayerItem::setHighlighted(const std::vector<size_t>& indices) {
    for (size_t i : highlighted_)
        isHighlighted_[i] = 0;
    highlighted_.clear();
    for (size_t i : indices)
        if (i < lights_.size() && !isHighlighted_[i]) {
            isHighlighted_[i] = 1;
            highlighted_.push_back(i);
        }
    declutterValid_ = false; // a highlighted label is drawn first
    update();
}

std::vector<size_t> LightsLayerItem::declutterLabels(const std::vector<QRectF>& rects,
                                                     const std::vector<int>& priority,
                                                     int alwaysFrom) {
    const size_t n = rects.size();
    std::vector<QRectF> norm(n);
    std::transform(rects.begin(), rects.end(), norm.begin(),
                   [](const QRectF& r) { return r.normalized(); });
    const auto prio = [&](size_t i) { return i < priority.size() ? priority[i] : 0; };
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return prio(a) > prio(b); });

    // The kept rectangles in a grid of cells as large as the largest rectangle: a rectangle
    // touches at most 2 x 2 cells, a candidate is tested against the few kept near it.
    double cell = 1.0;
    for (const QRectF& r : norm)
        if (std::isfinite(r.width()) && std::isfinite(r.height()))
            cell = std::max({cell, r.width(), r.height()});
    constexpr double kLimit = 1e9; // cells beyond it are one: far-off rectangles stay correct
    std::unordered_map<std::uint64_t, std::vector<size_t>> grid;
    const auto forCells = [&](const QRectF& r, auto&& f) {
        const auto x0 = clampedFloor(r.left() / cell, -kLimit, kLimit);
        const auto x1 = clampedFloor(r.right() / cell, -kLimit, kLimit);
        const auto y0 = clampedFloor(r.top() / cell, -kLimit, kLimit);
        const auto y1 = clampedFloor(r.bottom() / cell, -kLimit, kLimit);
        for (auto x = x0; x <= x1; ++x)
            for (auto y = y0; y <= y1; ++y)
                if (f((static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) |
                      static_cast<std::uint32_t>(y)))
                    return true;
        return false;
    };

    std::vector<char> kept(n, 0);
    for (size_t i : order) {
        const QRectF& r = norm[i];
        const bool blocks = !r.isEmpty() && std::isfinite(r.left()) && std::isfinite(r.top()) &&
                            std::isfinite(r.right()) && std::isfinite(r.bottom());
        if (blocks && prio(i) < alwaysFrom) {
            const bool clash = forCells(r, [&](std::uint64_t key) {
                const auto it = grid.find(key);
                if (it == grid.end())
                    return false;
                return std::any_of(it->second.begin(), it->second.end(),
                                   [&](size_t k) { return norm[k].intersects(r); });
            });
            if (clash)
                continue;
        }
        kept[i] = 1;
        if (blocks)
            forCells(r, [&](std::uint64_t key) {
                grid[key].push_back(i);
                return false;
            });
    }
    std::vector<size_t> out;
    for (size_t i = 0; i < n; ++i)
        if (kept[i])
            out.push_back(i);
    return out;
}

void LightsLayerItem::measureLabels(const QFont& font, const QPaintDevice* device) {
    const int dpiX = device ? device->logicalDpiX() : 0, dpiY = device ? device->logicalDpiY() : 0;
    if (!labelBoxes_.empty() && font == labelFont_ && dpiX == labelDpiX_ && dpiY == labelDpiY_)
        return;
    labelFont_ = font;
    labelDpiX_ = dpiX;
    labelDpiY_ = dpiY;
    const QFontMetricsF fm = device ? QFontMetricsF(font, device) : QFontMetricsF(font);
    labelBoxes_.assign(lights_.size(), QRectF());
    for (size_t i : labelled_)
        labelBoxes_[i] = labelBox(lights_[i].label, fm);
    declutterValid_ = false;
}

void LightsLayerItem::declutterFor(const QTransform& world) {
    // Overlaps do not change when the view pans: only the linear part matters.
    const QTransform linear(world.m11(), world.m12(), world.m21(), world.m22(), 0, 0);
    if (declutterValid_ && linear.m11() == declutterLinear_.m11() &&
        linear.m12() == declutterLinear_.m12() && linear.m21() == declutterLinear_.m21() &&
        linear.m22() == declutterLinear_.m22())
        return;
    std::vector<QRectF> rects;
    std::vector<int> priority;
    rects.reserve(labelled_.size());
    priority.reserve(labelled_.size());
    for (size_t i : labelled_) {
        rects.push_back(labelBoxes_[i].translated(linear.map(lights_[i].centre)));
        priority.push_back(isHighlighted_[i]                             ? kHighlightedLabel
                           : lights_[i].label.contains(QLatin1Char('[')) ? kCrossingLabel
                                                                         : kPlainLabel);
    }
    std::fill(labelKept_.begin(), labelKept_.end(), 0);
    for (size_t k : declutterLabels(rects, priority, kHighlightedLabel))
        labelKept_[labelled_[k]] = 1;
    declutterLinear_ = linear;
    declutterValid_ = true;
}

void LightsLayerItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
    drawnLabels_.clear();
    drawnLabelRects_.clear();
    const QTransform world = painter->worldTransform();
    const double lod = option->levelOfDetailFromTransform(world);
    // Below half a pixel per metre a tube is less than a pixel: thousands of them would only
    // smear the trajectory and cost the frame.
    if (lod < kMinZoom)
        return;
    const std::vector<size_t> shown = lightsIn(visibleItemArea(painter, option));
    const auto bar = [&](const LightMark& l) {
        const QPointF half(kLength / 2 * std::cos(l.theta), kLength / 2 * std::sin(l.theta));
        return QLineF(l.centre - half, l.centre + half);
    };
    std::map<QRgb, QVector<QLineF>> bars; // one drawLines call per colour
    std::vector<size_t> lit;              // the highlighted ones, drawn on top
    for (size_t i : shown) {
        if (isHighlighted_[i])
            lit.push_back(i);
        else
            bars[lights_[i].color.rgba()].append(bar(lights_[i]));
    }
    for (const auto& [rgba, lines] : bars) {
        QPen pen(QColor::fromRgba(rgba), kPenWidth, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->drawLines(lines);
    }
    if (!lit.empty()) {
        // Within kReach of the centre, where the culling and the bounds expect the drawing:
        // it only binds near kMinZoom.
        const double reachPx = kReach * lod - 1.0, halfPx = kLength / 2 * lod;
        const double width = std::min(3 * kPenWidth, 2 * (reachPx - halfPx));
        const double halo = std::min(halfPx + width / 2 + 4, reachPx - 1);
        painter->save();
        painter->resetTransform();
        QPen ring(kHighlight, 2);
        ring.setCosmetic(true);
        painter->setPen(ring);
        QColor glow = kHighlight;
        glow.setAlpha(60);
        painter->setBrush(glow);
        for (size_t i : lit)
            painter->drawEllipse(world.map(lights_[i].centre), halo, halo);
        painter->restore();
        QVector<QLineF> lines;
        for (size_t i : lit)
            lines.append(bar(lights_[i]));
        QPen pen(kHighlight, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->drawLines(lines);
    }
    // Labels only where they can be read: zoomed out they only overlap.
    if (lod < kLabelZoom)
        return;
    painter->save();
    painter->resetTransform();
    QFont f = painter->font();
    f.setPointSizeF(8.0);
    painter->setFont(f);
    measureLabels(f, painter->device());
    declutterFor(world);
    for (size_t i : shown)
        if (labelKept_[i])
            drawnLabels_.push_back(i);
    std::sort(drawnLabels_.begin(), drawnLabels_.end());
    for (size_t i : drawnLabels_) {
        const QPointF at = world.map(lights_[i].centre);
        drawLightLabel(painter, at, lights_[i].label,
                       isHighlighted_[i] ? kHighlight.darker(150) : lights_[i].color.darker(170));
        drawnLabelRects_.push_back(labelBoxes_[i].translated(at));
    }
    painter->restore();
}

void LightsLayerItem::hoverMoveEvent(QGraphicsSceneHoverEvent* event) {
    // Within a tube length of the cursor.
    const std::optional<size_t> under = nearest(event->pos(), kLength);
    setToolTip(under ? lights_[*under].label : QString());
}

} // namespace waymark::widgets
