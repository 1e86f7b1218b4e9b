#pragma once

#include <QPainter>
#include <QStyleOptionGraphicsItem>

namespace waymark::widgets {

// Returns the part of an item (item coordinates) that `painter` can actually show: the
// option's exposed rectangle clipped to the painter's clip or device. QGraphicsView::render()
// exposes the whole item, so an item spanning a large map must cull against this instead.
inline QRectF visibleItemArea(const QPainter* painter, const QStyleOptionGraphicsItem* option) {
    QRectF exposed = option->exposedRect;
    bool invertible = false;
    const QTransform toItem = painter->worldTransform().inverted(&invertible);
    if (invertible && painter->device()) {
        const QRectF deviceRect = painter->hasClipping()
                                      ? painter->clipBoundingRect()
                                      : toItem.mapRect(QRectF(0, 0, painter->device()->width(),
                                                              painter->device()->height()));
        exposed = exposed.intersected(deviceRect);
    }
    return exposed;
}

} // namespace waymark::widgets
