#include "topo_map_items.hpp"

#include "map_items.hpp"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QPainter>
#include <QPen>

#include <cmath>

namespace waymark::widgets {

namespace {

const QColor kNode{45, 55, 72};
const QColor kBranch{70, 110, 160};
const QColor kStub{110, 110, 110};
const QColor kUnknown{230, 120, 0};

QPen cosmeticPen(const QColor& c, double width, Qt::PenStyle style = Qt::SolidLine) {
    QPen pen(c, width, style, Qt::RoundCap, Qt::RoundJoin);
    pen.setCosmetic(true);
    return pen;
}

QFont labelFont(bool bold = false) {
    QFont f;
    f.setPointSizeF(8.5);
    f.setBold(bold);
    return f;
}

// A text in pixels, centred on its position, on a pale box so that it stays readable over
// the lines it labels.
class PixelLabelItem : public QGraphicsItem {
  public:
    PixelLabelItem(const QString& text, const QColor& color, bool bold, QGraphicsItem* parent)
        : QGraphicsItem(parent), text_(text), color_(color), font_(labelFont(bold)) {
        setFlag(ItemIgnoresTransformations, true);
        setZValue(2);
        const QFontMetricsF fm(font_);
        box_ = QRectF(0, 0, fm.horizontalAdvance(text_) + 6, fm.height() + 2);
        box_.moveCenter(QPointF(0, 0));
    }
    QRectF boundingRect() const override { return box_; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(255, 255, 255, 215));
        painter->drawRoundedRect(box_, 3, 3);
        painter->setFont(font_);
        painter->setPen(color_);
        painter->drawText(box_, Qt::AlignCenter, text_);
    }

  private:
    QString text_;
    QColor color_;
    QFont font_;
    QRectF box_;
};

} // namespace

QPointF topoPortDirection(int port) {
    static const QPointF d[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    return d[port & 3];
}

QPainterPath topoBranchPath(const TopoMap& map, int b, double stubLength) {
    const TopoBranch& br = map.branches[size_t(b)];
    QPainterPath path;
    if (!map.inUse(b))
        return path;
    auto at = [&](const BranchEnd& e) {
        const auto& s = map.nodes[size_t(e.node)].sketch;
        return QPointF(s.x(), s.y());
    };
    if (!br.explored()) {
        const BranchEnd& e = br.ends[0].open() ? br.ends[1] : br.ends[0];
        path.moveTo(at(e));
        path.lineTo(at(e) + stubLength * topoPortDirection(e.port));
        return path;
    }
    const QPointF a = at(br.ends[0]), z = at(br.ends[1]);
    const double gap = std::hypot(z.x() - a.x(), z.y() - a.y());
    // Control points along the ports: nearly straight when the ports face each other, a
    // visible loop when a branch comes back into its own node.
    const double reach = gap < 1e-6 ? 1.5 * stubLength : 0.35 * gap;
    path.moveTo(a);
    path.cubicTo(a + reach * topoPortDirection(br.ends[0].port),
                 z + reach * topoPortDirection(br.ends[1].port), z);
    return path;
}

// --- TopoNodeItem

TopoNodeItem::TopoNodeItem(const TopoMap& map, int node, QGraphicsItem* parent)
    : QGraphicsItem(parent), node_(node) {
    const TopoNode& n = map.nodes[size_t(node)];
    setPos(n.sketch.x(), n.sketch.y());
    setFlag(ItemIgnoresTransformations, true);
    setZValue(5);
    QStringList outlets;
    for (int d = 0; d < 4; ++d)
        if (n.ports[size_t(d)] >= 0)
            ports_.push_back(d);
    // The type seen arriving with heading 0 (+x), as the file's type_from_d0: one fixed
    // reference so that two nodes' types can be compared; the spokes show the outlets.
    label_ = QString::fromStdString(map.label(node)) + QStringLiteral(" · ") +
             QString::fromStdString(corridorTypeName(map.typeSeen(node, 0)));
    QStringList seen;
    for (int h = 0; h < 4; ++h)
        seen << QStringLiteral("%1°: %2").arg(h * 90).arg(
            QString::fromStdString(corridorTypeName(map.typeSeen(node, h))));
    setToolTip(QString::fromStdString(map.label(node)) + QStringLiteral("\n") +
               seen.join(QStringLiteral(", ")));
    // The label goes in the quarter between two directions without outlets if there is one
    // (north-east first, then the other quarters), so that it does not cover a branch.
    const QFontMetricsF fm(labelFont(true));
    const QSizeF size(fm.horizontalAdvance(label_) + 6, fm.height());
    const int quarters[4][2] = {{0, 1}, {3, 0}, {1, 2}, {2, 3}}; // NE, SE, NW, SW
    int best = 0, fewest = 3;
    for (int q = 0; q < 4; ++q) {
        const int spokes = (n.ports[size_t(quarters[q][0])] >= 0 ? 1 : 0) +
                           (n.ports[size_t(quarters[q][1])] >= 0 ? 1 : 0);
        if (spokes < fewest)
            best = q, fewest = spokes;
    }
    const bool right = best < 2, up = best == 0 || best == 2;
    labelBox_ = QRectF(QPointF(right ? kRadius + 2 : -kRadius - 2 - size.width(),
                               up ? -kRadius - 1 - size.height() : kRadius + 1),
                       size);
}

QRectF TopoNodeItem::boundingRect() const {
    return QRectF(-kSpoke - 2, -kSpoke - 2, 2 * kSpoke + 4, 2 * kSpoke + 4).united(labelBox_);
}

void TopoNodeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setPen(QPen(kNode, 3, Qt::SolidLine, Qt::RoundCap));
    for (int d : ports_) {
        const QPointF u = topoPortDirection(d);
        painter->drawLine(QPointF(0, 0), QPointF(u.x() * kSpoke, -u.y() * kSpoke)); // y down
    }
    painter->setPen(QPen(Qt::white, 1.5));
    painter->setBrush(kNode);
    painter->drawEllipse(QPointF(0, 0), kRadius, kRadius);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 215));
    painter->drawRoundedRect(labelBox_, 3, 3);
    painter->setFont(labelFont(true));
    painter->setPen(kNode);
    painter->drawText(labelBox_, Qt::AlignCenter, label_);
}

// --- TopoBranchItem

TopoBranchItem::TopoBranchItem(const QPainterPath& path, int branch, double length,
                               QGraphicsItem* parent)
    : QGraphicsPathItem(path, parent), branch_(branch),
      lengthText_(std::isnan(length) ? QStringLiteral("? m")
                                     : QStringLiteral("%1 m").arg(length, 0, 'f', 1)) {
    setPen(cosmeticPen(kBranch, 3));
    setZValue(1);
    auto* label =
        new PixelLabelItem(lengthText_, std::isnan(length) ? kUnknown : kBranch, false, this);
    label->setPos(path.pointAtPercent(0.5));
}

// --- TopoStubItem

TopoStubItem::TopoStubItem(const QPainterPath& path, int branch, QGraphicsItem* parent)
    : QGraphicsPathItem(path, parent), branch_(branch) {
    setPen(cosmeticPen(kStub, 2, Qt::DashLine));
    setZValue(1);
    setToolTip(QCoreApplication::translate("TopoMapView", "Unexplored corridor"));
    auto* mark = new PixelLabelItem(QStringLiteral("?"), kUnknown, true, this);
    mark->setPos(path.pointAtPercent(1.0));
}

// --- TopoRobotItem

TopoRobotItem::TopoRobotItem(QGraphicsItem* parent) : QGraphicsItem(parent) {
    setFlag(ItemIgnoresTransformations, true);
    setZValue(8);
}

void TopoRobotItem::place(const QPointF& at, const QPointF& direction) {
    prepareGeometryChange();
    setPos(at);
    angle_ = std::atan2(direction.y(), direction.x());
    update();
}

QRectF TopoRobotItem::boundingRect() const {
    return QRectF(-14, -14, 28, 28);
}

void TopoRobotItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->rotate(-angle_ * 180.0 / M_PI); // pixels have y down
    const QPointF arrow[] = {{12, 0}, {-8, 8}, {-4, 0}, {-8, -8}};
    painter->setPen(QPen(Qt::white, 1.5));
    painter->setBrush(palette::kRobot);
    painter->drawPolygon(arrow, 4);
}

// --- TopoDestinationItem

TopoDestinationItem::TopoDestinationItem(QGraphicsItem* parent) : QGraphicsItem(parent) {
    setFlag(ItemIgnoresTransformations, true);
    setZValue(7);
}

QRectF TopoDestinationItem::boundingRect() const {
    return QRectF(-9, -26, 24, 36);
}

void TopoDestinationItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setPen(QPen(palette::kJump, 2.5));
    painter->setBrush(Qt::NoBrush);
    painter->drawEllipse(QPointF(0, 0), 6, 6);
    painter->drawLine(QPointF(0, -6), QPointF(0, -24));
    painter->setPen(Qt::NoPen);
    painter->setBrush(palette::kJump);
    const QPointF flag[] = {{0, -24}, {12, -20}, {0, -16}};
    painter->drawPolygon(flag, 3);
}

} // namespace waymark::widgets
