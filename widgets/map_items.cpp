#include "map_items.hpp"

#include <QGraphicsSceneMouseEvent>
#include <QGraphicsSimpleTextItem>
#include <QPainter>
#include <QRadialGradient>
#include <QStyleOptionGraphicsItem>

#include <cmath>

namespace waymark::widgets {

namespace {

// Adds an upright text label to `parent`, `dx`, `dy` pixels from its origin.
void addLabel(QGraphicsItem* parent, const QString& text, const QColor& color, double dx, double dy,
              bool bold = false) {
    if (text.isEmpty())
        return;
    auto* label = new QGraphicsSimpleTextItem(text, parent);
    QFont f = label->font();
    f.setPointSizeF(8.0);
    f.setBold(bold);
    label->setFont(f);
    label->setBrush(color);
    label->setFlag(QGraphicsItem::ItemIgnoresTransformations, true);
    label->setTransform(QTransform::fromTranslate(dx, dy));
    label->setZValue(1);
}

QPen cosmeticPen(const QColor& c, double width, Qt::PenStyle style = Qt::SolidLine) {
    QPen pen(c, width, style, Qt::RoundCap, Qt::RoundJoin);
    pen.setCosmetic(true);
    return pen;
}

} // namespace

// --- LightItem

void drawLightLabel(QPainter* painter, const QPointF& at, const QString& label,
                    const QColor& color) {
    painter->setPen(color);
    // A crossing tag goes on a line of its own above the id: side by side, "u18 [C]" ran
    // into the next light's label five metres on.
    const int tag = label.indexOf(QStringLiteral(" ["));
    if (tag > 0) {
        painter->drawText(at + QPointF(5, -6), label.left(tag));
        painter->drawText(at + QPointF(5, -17), label.mid(tag + 1));
    } else {
        painter->drawText(at + QPointF(5, -6), label);
    }
}

LightItem::LightItem(double x, double y, double theta, const QColor& color, const QString& label,
                     QGraphicsItem* parent)
    : QGraphicsItem(parent), color_(color),
      half_(kLength / 2 * std::cos(theta), kLength / 2 * std::sin(theta)), label_(label) {
    setPos(x, y);
    setZValue(10);
    setFlag(ItemUsesExtendedStyleOption, true);
}

QRectF LightItem::boundingRect() const {
    // Room for the label at the zooms where it is drawn (kLabelZoom px/m and more).
    return QRectF(-kLength / 2 - 0.3, -kLength / 2 - 2.5, kLength + 6.0, kLength + 2.8);
}

void LightItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
    const double lod = option->levelOfDetailFromTransform(painter->worldTransform());
    // Below half a pixel per metre a tube is less than a pixel: thousands of them would only
    // smear the trajectory and cost the frame (StudioRender/1M).
    if (lod < kMinZoom)
        return;
    painter->setPen(cosmeticPen(color_, 5));
    painter->drawLine(-half_, half_);
    // Labels only where they can be read: thousands of text items made a large map's frame
    // take 100 ms (StudioRender/1M), and zoomed out they only overlap.
    if (label_.isEmpty() || lod < kLabelZoom)
        return;
    const QPointF at = painter->worldTransform().map(QPointF(0, 0));
    painter->save();
    painter->resetTransform();
    QFont f = painter->font();
    f.setPointSizeF(8.0);
    painter->setFont(f);
    drawLightLabel(painter, at, label_, color_.darker(170));
    painter->restore();
}

// --- FuzzyWaypointItem

FuzzyWaypointItem::FuzzyWaypointItem(const QPointF& centre, int number, QGraphicsItem* parent)
    : QGraphicsItem(parent) {
    setPos(centre);
    setZValue(20);
    addLabel(this, QString::number(number), palette::kRoute.darker(150), -4, -8, true);
}

QRectF FuzzyWaypointItem::boundingRect() const {
    return QRectF(-kRadius, -kRadius, 2 * kRadius, 2 * kRadius);
}

void FuzzyWaypointItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    QRadialGradient g(QPointF(0, 0), kRadius);
    QColor c = palette::kRoute;
    c.setAlpha(170);
    g.setColorAt(0.0, c);
    c.setAlpha(70);
    g.setColorAt(0.5, c);
    c.setAlpha(0);
    g.setColorAt(1.0, c);
    painter->setPen(Qt::NoPen);
    painter->setBrush(g);
    painter->drawEllipse(boundingRect());
}

// --- WaypointDotItem

WaypointDotItem::WaypointDotItem(const QPointF& centre, int number, QGraphicsItem* parent)
    : QGraphicsItem(parent) {
    setPos(centre);
    setZValue(20);
    setFlag(ItemIgnoresTransformations, true); // a constant size in pixels
    addLabel(this, QString::number(number), palette::kRoute.darker(160), 6, -18, true);
}

QRectF WaypointDotItem::boundingRect() const {
    return QRectF(-6, -6, 12, 12);
}

void WaypointDotItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setPen(QPen(Qt::white, 1.5));
    painter->setBrush(palette::kRoute);
    painter->drawEllipse(QPointF(0, 0), 5, 5);
}

// --- JumpMarkerItem

JumpMarkerItem::JumpMarkerItem(const QPointF& from, const QPointF& to, QGraphicsItem* parent)
    : QGraphicsItem(parent), to_(to - from) {
    setPos(from);
    setZValue(15);
    addLabel(this, QStringLiteral("J"), palette::kJump, 6, 2, true);
}

QRectF JumpMarkerItem::boundingRect() const {
    return QRectF(QPointF(0, 0), to_).normalized().adjusted(-1.2, -1.2, 1.2, 1.2);
}

void JumpMarkerItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setBrush(Qt::NoBrush);
    painter->setPen(cosmeticPen(palette::kJump, 2, Qt::DashLine));
    painter->drawLine(QPointF(0, 0), to_);
    painter->setPen(cosmeticPen(palette::kJump, 2));
    painter->drawEllipse(QPointF(0, 0), 1.0, 1.0);
    painter->drawEllipse(to_, 1.0, 1.0);
}

// --- RobotPoseItem

RobotPoseItem::RobotPoseItem(bool ghost, QGraphicsItem* parent)
    : QGraphicsItem(parent), ghost_(ghost) {
    setZValue(ghost ? 29 : 30);
}

void RobotPoseItem::setPose(double x, double y, double theta) {
    setPos(x, y);
    setRotation(theta * 180.0 / M_PI);
}

QRectF RobotPoseItem::boundingRect() const {
    return QRectF(-0.5, -0.5, 1.3, 1.0);
}

void RobotPoseItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    const QPointF tri[3] = {QPointF(0.7, 0), QPointF(-0.4, 0.4), QPointF(-0.4, -0.4)};
    QColor fill = ghost_ ? QColor(120, 120, 120, 90) : palette::kRobot;
    painter->setPen(cosmeticPen(ghost_ ? QColor(90, 90, 90, 150) : fill.darker(150), 1.5,
                                ghost_ ? Qt::DashLine : Qt::SolidLine));
    painter->setBrush(fill);
    painter->drawPolygon(tri, 3);
}

// --- LocalViewFrameItem

LocalViewFrameItem::LocalViewFrameItem(QGraphicsItem* parent) : QGraphicsObject(parent) {
    setFlag(ItemIsMovable, true);
    setCursor(Qt::OpenHandCursor);
    setZValue(40);
}

void LocalViewFrameItem::setFrame(const QPointF& centre, const QSizeF& halfSize) {
    prepareGeometryChange();
    half_ = halfSize;
    setPos(centre);
}

QRectF LocalViewFrameItem::boundingRect() const {
    return QRectF(-half_.width(), -half_.height(), 2 * half_.width(), 2 * half_.height());
}

void LocalViewFrameItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    QColor fill = palette::kRoute;
    fill.setAlpha(22);
    painter->setBrush(fill);
    painter->setPen(cosmeticPen(palette::kRoute.darker(120), 2, Qt::DashLine));
    painter->drawRect(boundingRect());
}

void LocalViewFrameItem::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
    QGraphicsObject::mouseReleaseEvent(event);
    emit moveRequested(pos());
}

} // namespace waymark::widgets
