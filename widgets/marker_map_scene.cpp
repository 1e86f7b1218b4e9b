#include "marker_map_scene.hpp"

#include "map_items.hpp"

#include <QFontMetricsF>
#include <QGraphicsLineItem>
#include <QGraphicsPathItem>
#include <QPainter>
#include <QPainterPath>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>
#include <limits>

namespace waymark::widgets {

namespace {

// Room to pan around the content, metres.
constexpr double kPanMargin = 10.0;
// Margin of a map's box around its content, metres.
constexpr double kBoxMargin = 1.0;

QPen cosmeticPen(const QColor& c, double width, Qt::PenStyle style = Qt::SolidLine) {
    QPen pen(c, width, style, Qt::RoundCap, Qt::RoundJoin);
    pen.setCosmetic(true);
    return pen;
}

QFont labelFont(const QFont& base, bool bold = false) {
    QFont f = base;
    f.setPointSizeF(8.0);
    f.setBold(bold);
    return f;
}

// Draws `text` centred on `centre` (device pixels) over a pale backing so that it stays legible
// on links and box edges.
void drawBackedText(QPainter* painter, const QPointF& centre, const QString& text,
                    const QColor& color) {
    const QFontMetricsF fm(painter->font());
    const QSizeF size(fm.horizontalAdvance(text) + 4, fm.height());
    const QRectF box(centre - QPointF(size.width() / 2, size.height() / 2), size);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 200));
    painter->drawRoundedRect(box, 2, 2);
    painter->setPen(color);
    painter->drawText(box, Qt::AlignCenter, text);
}

struct LabelPlace {
    double zoom; // drawn from this many px per metre
    bool below;  // under the anchor instead of above it
};

// The zoom from which label `i` at `a` clears label `j` at `b` when both sit on the same side.
double clearingZoom(const QPointF& a, const QSizeF& sa, const QPointF& b, const QSizeF& sb) {
    const double dx = a.x() - b.x(), dy = a.y() - b.y();
    const double w = (dx >= 0 ? sb.width() : sa.width()) + 6;
    const double h = std::max(sa.height(), sb.height()) + 2;
    // Apart along either axis is enough.
    const double sx = std::abs(dx) > 1e-9 ? w / std::abs(dx) : 1e9;
    const double sy = std::abs(dy) > 1e-9 ? h / std::abs(dy) : 1e9;
    return std::min(sx, sy);
}

// Places labels of `size` (px) anchored at `at` (m): each is drawn from `minZoom`, or more until
// it clears every label before it (a greedy declutter: earlier labels win). With `twoSides`, a
// label may go under its anchor when that shows it sooner; one above and one below an anchor
// no higher than the other's never meet. Zoomed in, every label shows.
std::vector<LabelPlace> declutter(const std::vector<QPointF>& at, const std::vector<QSizeF>& size,
                                  double minZoom, bool twoSides) {
    std::vector<LabelPlace> out;
    for (size_t i = 0; i < at.size(); ++i) {
        LabelPlace best{1e18, false};
        for (const bool below : {false, true}) {
            if (below && !twoSides)
                break;
            double z = minZoom;
            for (size_t j = 0; j < i; ++j) {
                const bool apart = below != out[j].below &&
                                   (below ? at[i].y() <= at[j].y() : at[i].y() >= at[j].y());
                if (!apart)
                    z = std::max(z, clearingZoom(at[i], size[i], at[j], size[j]));
            }
            if (z < best.zoom)
                best = {z, below};
        }
        out.push_back(best);
    }
    return out;
}

QSizeF labelSize(const QString& text) {
    const QFontMetricsF fm(labelFont(QFont(), true));
    return QSizeF(fm.horizontalAdvance(text) + 4, fm.height());
}

// The bounding box of a global map's content in its own frame.
QRectF contentBox(const GlobalMap& map) {
    double x0 = std::numeric_limits<double>::max(), y0 = x0;
    double x1 = std::numeric_limits<double>::lowest(), y1 = x1;
    auto add = [&](double x, double y) {
        x0 = std::min(x0, x);
        y0 = std::min(y0, y);
        x1 = std::max(x1, x);
        y1 = std::max(y1, y);
    };
    for (const auto& [name, pose] : map.observation_points)
        add(pose.x(), pose.y());
    for (const auto& [label, code] : map.codes)
        add(code.pose.x(), code.pose.y());
    for (const auto& a : map.annotations)
        add(a.position.x(), a.position.y());
    if (x0 > x1)
        return QRectF(-1, -1, 2, 2);
    return QRectF(QPointF(x0, y0), QPointF(x1, y1))
        .adjusted(-kBoxMargin, -kBoxMargin, kBoxMargin, kBoxMargin);
}

// A point of a planned path: a dot of constant size in pixels.
class PathDotItem : public QGraphicsItem {
  public:
    PathDotItem(const QPointF& at, QGraphicsItem* parent) : QGraphicsItem(parent) {
        setPos(at);
        setZValue(20);
        setFlag(ItemIgnoresTransformations, true);
    }
    QRectF boundingRect() const override { return QRectF(-6, -6, 12, 12); }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
        painter->setPen(QPen(Qt::white, 1.5));
        painter->setBrush(palette::kRoute);
        painter->drawEllipse(QPointF(0, 0), 5, 5);
    }
};

// The destination of a planned path: a ring with a cross, in pixels.
class DestinationItem : public QGraphicsItem {
  public:
    DestinationItem(const QPointF& at, QGraphicsItem* parent) : QGraphicsItem(parent) {
        setPos(at);
        setZValue(21);
        setFlag(ItemIgnoresTransformations, true);
    }
    QRectF boundingRect() const override { return QRectF(-10, -10, 20, 20); }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
        painter->setBrush(QColor(255, 255, 255, 180));
        painter->setPen(QPen(palette::kJump, 2.5));
        painter->drawEllipse(QPointF(0, 0), 8, 8);
        painter->drawLine(QPointF(-4, 0), QPointF(4, 0));
        painter->drawLine(QPointF(0, -4), QPointF(0, 4));
    }
};

} // namespace

// --- CodeArrowItem

CodeArrowItem::CodeArrowItem(const MappedCode& code, const QColor& color, QGraphicsItem* parent)
    : QGraphicsItem(parent), color_(color), label_(QString::fromStdString(code.label)) {
    // Local +x is the face direction: the item is turned by the yaw as RobotPoseItem is.
    setPos(code.pose.x(), code.pose.y());
    setRotation(code.pose.theta * 180.0 / M_PI);
    setZValue(12);
    setToolTip(label_);
}

void CodeArrowItem::setLabelZoom(double pixelsPerMetre) {
    prepareGeometryChange();
    labelZoom_ = std::max(pixelsPerMetre, kLabelZoom);
}

QRectF CodeArrowItem::boundingRect() const {
    // Room for the label behind the face at the zooms where it is drawn (labelZoom_ and more:
    // up to about 60 px of text and gap), whatever the rotation.
    const double r = std::max(kArrow + 0.05, 60.0 / labelZoom_);
    return QRectF(-r, -r, 2 * r, 2 * r);
}

void CodeArrowItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
    const double lod = option->levelOfDetailFromTransform(painter->worldTransform());
    painter->setBrush(Qt::NoBrush);
    painter->setPen(cosmeticPen(color_.darker(140), 4));
    painter->drawLine(QPointF(0, -kBar / 2), QPointF(0, kBar / 2));
    painter->setPen(cosmeticPen(color_, 2));
    const double head = 0.12;
    painter->drawLine(QPointF(0, 0), QPointF(kArrow, 0));
    painter->drawLine(QPointF(kArrow, 0), QPointF(kArrow - head, head * 0.6));
    painter->drawLine(QPointF(kArrow, 0), QPointF(kArrow - head, -head * 0.6));
    if (label_.isEmpty() || lod < labelZoom_)
        return;
    // The label goes behind the face (the wall side), where no arrow is drawn.
    const QTransform t = painter->worldTransform();
    const QPointF origin = t.map(QPointF(0, 0));
    QPointF dir = t.map(QPointF(1, 0)) - origin;
    const double len = std::hypot(dir.x(), dir.y());
    if (len <= 0)
        return;
    dir /= len;
    painter->save();
    painter->resetTransform();
    painter->setFont(labelFont(painter->font(), true));
    const QFontMetricsF fm(painter->font());
    const double w = fm.horizontalAdvance(label_) + 4, h = fm.height();
    const double reach = 8 + 0.5 * (std::abs(dir.x()) * w + std::abs(dir.y()) * h);
    drawBackedText(painter, origin - dir * reach, label_, color_.darker(170));
    painter->restore();
}

// --- ObservationPointItem

ObservationPointItem::ObservationPointItem(const QString& name, const Pose2& pose,
                                           const QColor& color, QGraphicsItem* parent)
    : QGraphicsItem(parent), name_(name), color_(color) {
    setPos(pose.x(), pose.y());
    setRotation(pose.theta * 180.0 / M_PI);
    setZValue(14);
    setToolTip(name_);
}

void ObservationPointItem::setLabelPlace(double pixelsPerMetre, bool below) {
    prepareGeometryChange();
    labelZoom_ = std::max(pixelsPerMetre, kLabelZoom);
    labelBelow_ = below;
}

QRectF ObservationPointItem::boundingRect() const {
    // The name reaches about 120 px from the centre at the zooms where it is drawn.
    const double r = std::max(kRadius * 2, 120.0 / labelZoom_);
    return QRectF(-r, -r, 2 * r, 2 * r);
}

void ObservationPointItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option,
                                 QWidget*) {
    const double lod = option->levelOfDetailFromTransform(painter->worldTransform());
    QColor fill = color_;
    fill.setAlpha(60);
    painter->setBrush(fill);
    painter->setPen(cosmeticPen(color_.darker(130), 2));
    painter->drawEllipse(QPointF(0, 0), kRadius, kRadius);
    painter->drawLine(QPointF(kRadius, 0), QPointF(kRadius * 1.8, 0));
    if (lod < labelZoom_)
        return;
    // The name above and to the right of the ring, upright whatever the heading.
    const QPointF at = painter->worldTransform().map(QPointF(0, 0));
    const double ring = kRadius * lod;
    painter->save();
    painter->resetTransform();
    painter->setFont(labelFont(painter->font(), true));
    const QFontMetricsF fm(painter->font());
    const double w = fm.horizontalAdvance(name_) + 4;
    const double dy = (ring + fm.height() / 2) * (labelBelow_ ? 1 : -1);
    drawBackedText(painter, at + QPointF(ring + 3 + w / 2, dy), name_, color_.darker(200));
    painter->restore();
}

// --- AnnotationFlagItem

AnnotationFlagItem::AnnotationFlagItem(const Annotation& annotation, QGraphicsItem* parent)
    : QGraphicsItem(parent), text_(QString::fromStdString(annotation.text)) {
    setPos(annotation.position.x(), annotation.position.y());
    setZValue(16);
    setFlag(ItemIgnoresTransformations, true); // a flag of constant size in pixels
    setToolTip(text_);
}

QRectF AnnotationFlagItem::boundingRect() const {
    return QRectF(-2, -24, 14 + 8 * text_.size() + 10, 28);
}

void AnnotationFlagItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    const QColor c(120, 70, 20);
    painter->setPen(QPen(c, 1.5));
    painter->drawLine(QPointF(0, 0), QPointF(0, -20));
    const QPointF flag[3] = {QPointF(0, -20), QPointF(10, -16), QPointF(0, -12)};
    painter->setBrush(QColor(240, 150, 40));
    painter->drawPolygon(flag, 3);
    painter->setFont(labelFont(painter->font()));
    const QFontMetricsF fm(painter->font());
    drawBackedText(painter, QPointF(13 + (fm.horizontalAdvance(text_) + 4) / 2, -16), text_, c);
}

// --- GlobalMapFrameItem

GlobalMapFrameItem::GlobalMapFrameItem(const QRectF& content, const QColor& color,
                                       const QString& title, QGraphicsItem* parent)
    : QGraphicsItem(parent), box_(content), color_(color), title_(title) {
    setZValue(0);
}

QRectF GlobalMapFrameItem::boundingRect() const {
    // The title above the box: about 1 m at the zooms a whole map is looked at.
    return box_.adjusted(0, 0, 0, 1.0);
}

void GlobalMapFrameItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    QColor fill = color_;
    fill.setAlpha(18);
    painter->setBrush(fill);
    painter->setPen(cosmeticPen(color_, 1.5, Qt::DashLine));
    painter->drawRect(box_);
    // The title just above the top-left corner (y is up: the top is box_.bottom()), clear of
    // the labels inside.
    const QPointF corner = painter->worldTransform().map(QPointF(box_.left(), box_.bottom()));
    painter->save();
    painter->resetTransform();
    QFont f = painter->font();
    f.setPointSizeF(10.0);
    f.setBold(true);
    painter->setFont(f);
    painter->setPen(color_.darker(150));
    painter->drawText(corner + QPointF(2, -5), title_);
    painter->restore();
}

// --- MarkerMapScene

MarkerMapScene::MarkerMapScene(QObject* parent) : QGraphicsScene(parent) {
    robot_ = new RobotPoseItem(false);
    robot_->setVisible(false);
    addItem(robot_);
}

QColor MarkerMapScene::mapColor(int index) {
    // Distinct hues that stay readable on the light background; they repeat past eight maps.
    // No blue: the planned path is drawn in the route blue over them.
    static const QColor colors[] = {{120, 70, 170}, {200, 90, 20}, {20, 135, 140}, {150, 120, 20},
                                    {180, 50, 120}, {70, 130, 50}, {160, 60, 60},  {90, 90, 90}};
    return colors[static_cast<size_t>(std::max(index, 0)) % std::size(colors)];
}

void MarkerMapScene::setMarkerMap(const MarkerMap* map) {
    std::vector<const GlobalMap*> maps;
    if (map)
        for (const auto& g : map->global_maps)
            maps.push_back(&g);
    setMaps(maps);
}

void MarkerMapScene::setMaps(const std::vector<const GlobalMap*>& maps) {
    clearPath();
    robot_->setVisible(false);
    for (GlobalMapFrameItem* f : frames_)
        delete f; // its children with it
    frames_.clear();
    codes_.clear();
    points_.clear();
    links_.clear();
    annotations_.clear();

    double right = 0;
    for (const GlobalMap* map : maps) {
        if (!map)
            continue;
        const int index = static_cast<int>(frames_.size());
        const QColor color = mapColor(index);
        const QRectF box = contentBox(*map);
        // Frames are unrelated: the first map keeps its own, the next ones start kGap to the
        // right of the previous box.
        const double dx = index == 0 ? 0.0 : right + kGap - box.left();
        right = box.right() + dx;
        auto* frame = new GlobalMapFrameItem(box, color, tr("map %1").arg(index + 1));
        frame->setPos(dx, 0);
        addItem(frame);
        frames_.push_back(frame);

        QPen linkPen = cosmeticPen(color.lighter(120), 1.2, Qt::DashLine);
        for (const auto& [a, b] : map->links) {
            const auto pa = map->observation_points.find(a);
            const auto pb = map->observation_points.find(b);
            if (pa == map->observation_points.end() || pb == map->observation_points.end())
                continue;
            auto* line = new QGraphicsLineItem(pa->second.x(), pa->second.y(), pb->second.x(),
                                               pb->second.y(), frame);
            line->setPen(linkPen);
            line->setZValue(5);
            links_.push_back(line);
        }
        // Labels of close codes (points) take turns: each is drawn from the zoom where it
        // clears the ones before it.
        std::vector<QPointF> at;
        std::vector<QSizeF> sizes;
        const size_t firstCode = codes_.size();
        for (const auto& [label, code] : map->codes) {
            codes_.push_back(new CodeArrowItem(code, color, frame));
            at.emplace_back(code.pose.x(), code.pose.y());
            sizes.push_back(labelSize(codes_.back()->label()));
        }
        std::vector<LabelPlace> place = declutter(at, sizes, CodeArrowItem::kLabelZoom, false);
        for (size_t i = 0; i < place.size(); ++i)
            codes_[firstCode + i]->setLabelZoom(place[i].zoom);
        at.clear();
        sizes.clear();
        const size_t firstPoint = points_.size();
        for (const auto& [name, pose] : map->observation_points) {
            points_.push_back(
                new ObservationPointItem(QString::fromStdString(name), pose, color, frame));
            at.emplace_back(pose.x(), pose.y());
            sizes.push_back(labelSize(points_.back()->name()));
        }
        place = declutter(at, sizes, ObservationPointItem::kLabelZoom, true);
        for (size_t i = 0; i < place.size(); ++i)
            points_[firstPoint + i]->setLabelPlace(place[i].zoom, place[i].below);
        for (const auto& a : map->annotations)
            annotations_.push_back(new AnnotationFlagItem(a, frame));
    }
    updateSceneRect();
}

QPointF MarkerMapScene::mapOffset(int index) const {
    if (index < 0 || index >= mapCount())
        return {};
    return frames_[static_cast<size_t>(index)]->pos();
}

QPointF MarkerMapScene::mapToScene(int mapIndex, const Eigen::Vector2d& p) const {
    return QPointF(p.x(), p.y()) + mapOffset(mapIndex);
}

std::optional<std::pair<int, Eigen::Vector2d>>
MarkerMapScene::sceneToMap(const QPointF& scenePos) const {
    int best = -1;
    double bestDistance = std::numeric_limits<double>::max();
    for (int i = 0; i < mapCount(); ++i) {
        const QRectF box = frames_[static_cast<size_t>(i)]->sceneBoundingRect();
        const double dx = std::max({box.left() - scenePos.x(), 0.0, scenePos.x() - box.right()});
        const double dy = std::max({box.top() - scenePos.y(), 0.0, scenePos.y() - box.bottom()});
        const double d = std::hypot(dx, dy);
        if (d < bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    if (best < 0)
        return std::nullopt;
    const QPointF local = scenePos - mapOffset(best);
    return std::make_pair(best, Eigen::Vector2d(local.x(), local.y()));
}

void MarkerMapScene::clearPath() {
    for (QGraphicsItem* item : path_)
        delete item;
    path_.clear();
}

void MarkerMapScene::setPlannedPath(const std::vector<Eigen::Vector2d>& path, int mapIndex) {
    clearPath();
    if (path.empty() || mapIndex < 0 || mapIndex >= mapCount())
        return;
    GlobalMapFrameItem* frame = frames_[static_cast<size_t>(mapIndex)];
    QPainterPath line;
    line.moveTo(path.front().x(), path.front().y());
    for (size_t i = 1; i < path.size(); ++i)
        line.lineTo(path[i].x(), path[i].y());
    auto* polyline = new QGraphicsPathItem(line, frame);
    polyline->setPen(cosmeticPen(palette::kRoute, 3));
    polyline->setZValue(18);
    path_.push_back(polyline);
    // Plain dots: the points' names are already beside them.
    for (size_t i = 0; i + 1 < path.size(); ++i)
        path_.push_back(new PathDotItem(QPointF(path[i].x(), path[i].y()), frame));
    path_.push_back(new DestinationItem(QPointF(path.back().x(), path.back().y()), frame));
}

void MarkerMapScene::setRobotPose(const std::optional<Pose2>& pose, int mapIndex) {
    if (!pose || mapIndex < 0 || mapIndex >= mapCount()) {
        robot_->setVisible(false);
        return;
    }
    const QPointF at = mapToScene(mapIndex, pose->t);
    robot_->setPose(at.x(), at.y(), pose->theta);
    robot_->setVisible(true);
}

void MarkerMapScene::updateSceneRect() {
    QRectF r;
    for (const GlobalMapFrameItem* f : frames_)
        r = r.united(f->sceneBoundingRect());
    if (r.isEmpty())
        r = QRectF(-5, -5, 10, 10);
    setSceneRect(r.adjusted(-kPanMargin, -kPanMargin, kPanMargin, kPanMargin));
}

} // namespace waymark::widgets
