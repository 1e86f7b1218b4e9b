#include "topo_map_view.hpp"

#include "topo_map_items.hpp"

#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QMouseEvent>

#include <algorithm>
#include <cmath>

namespace waymark::widgets {

namespace {
constexpr double kBranchHitPx = 7.0; // a click this close to a branch picks it
constexpr int kSamples = 64;         // points a branch curve is measured by

double distance(const QPointF& a, const QPointF& b) {
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// Where `p` projects onto `path`: the fraction of its arc length (0..1), the point and its
// distance from `p`.
struct Projection {
    double fraction = 0.0;
    QPointF point;
    double distance = 1e300;
};

Projection project(const QPainterPath& path, const QPointF& p) {
    Projection best;
    QPointF a = path.pointAtPercent(0.0);
    for (int k = 1; k <= kSamples; ++k) {
        const QPointF b = path.pointAtPercent(double(k) / kSamples);
        const QPointF ab = b - a;
        const double len2 = QPointF::dotProduct(ab, ab);
        const double u =
            len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
        const QPointF q = a + u * ab;
        if (const double d = distance(p, q); d < best.distance)
            best = {(k - 1 + u) / kSamples, q, d};
        a = b;
    }
    return best;
}
} // namespace

TopoMapView::TopoMapView(QWidget* parent) : MapView(parent) {
    setScene(new QGraphicsScene(this));
    setBackgroundBrush(QColor(250, 250, 248));
    connect(this, &MapView::sceneClicked, this, &TopoMapView::onClicked);
}

void TopoMapView::setMap(const TopoMap& map, bool fit) {
    map_ = map;
    if (robotState_ &&
        (robotState_->branch < 0 || robotState_->branch >= int(map_.branches.size()) ||
         !map_.inUse(robotState_->branch)))
        robotState_.reset();
    rebuild(fit);
}

void TopoMapView::rebuild(bool fit) {
    scene()->clear();
    nodes_.clear();
    branches_.clear();
    stubs_.clear();
    robot_ = nullptr;
    destination_ = nullptr;
    // Stubs and loops are drawn at a fraction of a typical branch so that they read at the
    // map's scale.
    std::vector<double> gaps;
    for (const TopoBranch& b : map_.branches)
        if (b.explored()) {
            const auto& s0 = map_.nodes[size_t(b.ends[0].node)].sketch;
            const auto& s1 = map_.nodes[size_t(b.ends[1].node)].sketch;
            if (const double g = (s1 - s0).norm(); g > 1e-6)
                gaps.push_back(g);
        }
    stubLength_ = 2.0;
    if (!gaps.empty()) {
        std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
        stubLength_ = std::clamp(0.4 * gaps[gaps.size() / 2], 0.5, 6.0);
    }
    QRectF extent;
    for (int b = 0; b < int(map_.branches.size()); ++b) {
        const QPainterPath path = topoBranchPath(map_, b, stubLength_);
        if (path.isEmpty())
            continue;
        extent = extent.united(path.boundingRect());
        if (map_.branches[size_t(b)].explored()) {
            branches_.push_back(new TopoBranchItem(path, b, map_.branches[size_t(b)].length));
            scene()->addItem(branches_.back());
        } else {
            stubs_.push_back(new TopoStubItem(path, b));
            scene()->addItem(stubs_.back());
        }
    }
    for (int n = 0; n < int(map_.nodes.size()); ++n) {
        nodes_.push_back(new TopoNodeItem(map_, n));
        scene()->addItem(nodes_.back());
        const QPointF p = nodes_.back()->pos();
        extent = extent.united(QRectF(p, QSizeF(1e-3, 1e-3)));
    }
    // Room for the labels drawn in pixels beside the nodes (a fit leaves those out).
    extent.adjust(-stubLength_, -stubLength_, 2 * stubLength_, stubLength_);
    extent_ = scene()->addRect(extent, Qt::NoPen, Qt::NoBrush);
    extent_->setZValue(-1);
    scene()->setSceneRect(
        extent.adjusted(-extent.width(), -extent.height(), extent.width(), extent.height()));
    robot_ = new TopoRobotItem;
    scene()->addItem(robot_);
    destination_ = new TopoDestinationItem;
    destination_->setVisible(false);
    scene()->addItem(destination_);
    placeRobot();
    if (fit)
        fitToContent();
}

void TopoMapView::setRobotState(const std::optional<TopoState>& state) {
    robotState_ = state;
    if (state && (state->branch < 0 || state->branch >= int(map_.branches.size()) ||
                  !map_.inUse(state->branch)))
        robotState_.reset();
    placeRobot();
}

void TopoMapView::placeRobot() {
    if (!robot_)
        return;
    robot_->setVisible(robotState_.has_value());
    if (!robotState_)
        return;
    const QPainterPath path = topoBranchPath(map_, robotState_->branch, stubLength_);
    const TopoBranch& b = map_.branches[size_t(robotState_->branch)];
    // A stub's path starts at its node; otherwise the path runs from end 0 to end 1.
    const bool forward =
        b.explored() ? robotState_->toward == 1 : b.ends[robotState_->toward].open();
    const double t = forward ? 0.62 : 0.38;
    const QPointF a = path.pointAtPercent(std::max(0.0, t - 0.02));
    const QPointF z = path.pointAtPercent(std::min(1.0, t + 0.02));
    robot_->place(path.pointAtPercent(t), forward ? z - a : a - z);
}

void TopoMapView::setDestinationMark(const std::optional<QPointF>& scenePos) {
    if (!destination_)
        return;
    destination_->setVisible(scenePos.has_value());
    if (scenePos)
        destination_->setPos(*scenePos);
}

int TopoMapView::nodeAt(const QPointF& scenePos) const {
    const double tolerance = TopoNodeItem::kHitPx / pixelsPerMetre();
    int best = -1;
    double bestDistance = tolerance;
    for (const TopoNodeItem* item : nodes_)
        if (const double d = distance(item->pos(), scenePos); d <= bestDistance)
            best = item->node(), bestDistance = d;
    return best;
}

int TopoMapView::branchAt(const QPointF& scenePos) const {
    const double tolerance = kBranchHitPx / pixelsPerMetre();
    int best = -1;
    double bestDistance = tolerance;
    for (const TopoBranchItem* item : branches_)
        if (const double d = project(item->path(), scenePos).distance; d <= bestDistance)
            best = item->branch(), bestDistance = d;
    return best;
}

void TopoMapView::onClicked(QPointF scenePos) {
    if (nodeAt(scenePos) >= 0)
        return; // a node: double click renames it
    const int b = branchAt(scenePos);
    if (b < 0)
        return;
    const QPainterPath path = topoBranchPath(map_, b, stubLength_);
    const Projection p = project(path, scenePos);
    const TopoBranch& br = map_.branches[size_t(b)];
    const double length = std::isnan(br.length) ? path.length() : br.length;
    const double along = std::clamp(p.fraction * length, 0.0, length);
    // From the nearer end: the shorter the distance, the less the branch's length error counts.
    const bool fromStart = along <= length / 2;
    const QString a = QString::fromStdString(map_.label(br.ends[0].node));
    const QString z = QString::fromStdString(map_.label(br.ends[1].node));
    if (fromStart)
        emit placeClicked(a, z, along, p.point);
    else
        emit placeClicked(z, a, length - along, p.point);
}

void TopoMapView::mouseDoubleClickEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        if (const int n = nodeAt(mapToScene(event->pos())); n >= 0) {
            emit renameRequested(n);
            event->accept();
            return;
        }
    }
    MapView::mouseDoubleClickEvent(event);
}

} // namespace waymark::widgets
