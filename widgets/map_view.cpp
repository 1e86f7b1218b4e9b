#include "map_view.hpp"

#include <QGraphicsItem>
#include <QMouseEvent>
#include <QScrollBar>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace waymark::widgets {

namespace {
constexpr int kClickSlop = 4; // pixels a click may move before it becomes a pan
constexpr double kMinPixelsPerMetre = 0.02;
constexpr double kMaxPixelsPerMetre = 5000.0;
} // namespace

MapView::MapView(QWidget* parent) : QGraphicsView(parent) {
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setRenderHint(QPainter::Antialiasing, true);
    setViewportUpdateMode(QGraphicsView::SmartViewportUpdate);
    setDragMode(QGraphicsView::NoDrag);
    setMouseTracking(true);
    // Map coordinates have y up; the scene keeps them, the view flips.
    setTransform(QTransform::fromScale(20.0, -20.0));
}

void MapView::showEvent(QShowEvent* event) {
    QGraphicsView::showEvent(event);
    if (fitPending_)
        fitToContent();
}

void MapView::resizeEvent(QResizeEvent* event) {
    QGraphicsView::resizeEvent(event);
    // Until the user zooms or pans, the view keeps showing the whole map as docks settle.
    if (fitPending_ || autoFit_)
        fitToContent();
}

double MapView::pixelsPerMetre() const {
    return std::hypot(transform().m11(), transform().m12());
}

void MapView::refitUnlessZoomed() {
    if (followsContent())
        fitToContent();
}

void MapView::fitToContent() {
    if (!scene())
        return;
    // A view in a hidden tab has no real size yet: fit when it is shown.
    if (!isVisible() || viewport()->width() < 50 || viewport()->height() < 50) {
        fitPending_ = true;
        return;
    }
    fitPending_ = false;
    autoFit_ = true;
    // Items drawn in pixels (labels, markers) have no extent in metres: leave them out.
    QRectF r;
    for (QGraphicsItem* item : scene()->items()) {
        if (item->parentItem() || !item->isVisible() ||
            (item->flags() & QGraphicsItem::ItemIgnoresTransformations))
            continue;
        r = r.united(item->sceneBoundingRect());
    }
    if (r.isEmpty())
        return;
    const double margin = 0.05 * std::max(r.width(), r.height()) + 0.5;
    r.adjust(-margin, -margin, margin, margin);
    fitInView(r, Qt::KeepAspectRatio);
}

void MapView::wheelEvent(QWheelEvent* event) {
    autoFit_ = false;
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0)
        return;
    const double ppm = pixelsPerMetre();
    const double factor =
        std::clamp(ppm * std::pow(1.25, steps), kMinPixelsPerMetre, kMaxPixelsPerMetre) / ppm;
    // Keep the map point under the cursor in place (done by hand: AnchorUnderMouse needs a real
    // pointer over the widget).
    const QPoint cursor = event->position().toPoint();
    const QPointF anchor = mapToScene(cursor);
    const ViewportAnchor previous = transformationAnchor();
    setTransformationAnchor(QGraphicsView::NoAnchor);
    scale(factor, factor);
    setTransformationAnchor(previous);
    const QPoint drift = mapFromScene(anchor) - cursor;
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() + drift.x());
    verticalScrollBar()->setValue(verticalScrollBar()->value() + drift.y());
    event->accept();
}

bool MapView::itemWantsMouse(const QPoint& viewPos) const {
    for (QGraphicsItem* item : items(viewPos)) {
        if (item->flags() & (QGraphicsItem::ItemIsMovable | QGraphicsItem::ItemIsSelectable))
            return true;
    }
    return false;
}

void MapView::mousePressEvent(QMouseEvent* event) {
    pressPos_ = lastPos_ = event->pos();
    pressButton_ = event->button();
    if (event->button() == Qt::MiddleButton) {
        gesture_ = Gesture::Panning;
        autoFit_ = false;
        viewport()->setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    if (event->button() == Qt::LeftButton) {
        if (itemWantsMouse(event->pos())) {
            gesture_ = Gesture::ItemDrag;
            QGraphicsView::mousePressEvent(event);
            return;
        }
        gesture_ = Gesture::MaybeClick;
        event->accept();
        return;
    }
    QGraphicsView::mousePressEvent(event);
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
    if (gesture_ == Gesture::MaybeClick &&
        (event->pos() - pressPos_).manhattanLength() > kClickSlop) {
        gesture_ = Gesture::Panning;
        autoFit_ = false;
        viewport()->setCursor(Qt::ClosedHandCursor);
    }
    if (gesture_ == Gesture::Panning) {
        const QPoint d = event->pos() - lastPos_;
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        lastPos_ = event->pos();
        event->accept();
        return;
    }
    if (gesture_ == Gesture::None)
        emit sceneHovered(mapToScene(event->pos()));
    QGraphicsView::mouseMoveEvent(event);
}

void MapView::leaveEvent(QEvent* event) {
    emit hoverLeft();
    QGraphicsView::leaveEvent(event);
}

void MapView::mouseReleaseEvent(QMouseEvent* event) {
    const Gesture g = gesture_;
    gesture_ = Gesture::None;
    if (event->button() != pressButton_ && g != Gesture::None) {
        QGraphicsView::mouseReleaseEvent(event);
        return;
    }
    switch (g) {
    case Gesture::MaybeClick:
        emit sceneClicked(mapToScene(event->pos()), event->modifiers());
        event->accept();
        return;
    case Gesture::Panning:
        viewport()->unsetCursor();
        emit panFinished(mapToScene(viewport()->rect().center()));
        event->accept();
        return;
    default:
        QGraphicsView::mouseReleaseEvent(event);
    }
}

} // namespace waymark::widgets
