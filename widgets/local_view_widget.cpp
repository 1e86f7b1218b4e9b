#include "local_view_widget.hpp"

#include "lights_layer_item.hpp"

#include "map_items.hpp"
#include "trajectory_item.hpp"

#include <QGraphicsLineItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QPen>

#include <algorithm>
#include <cmath>

namespace waymark::widgets {

namespace {
QPointF toQt(const Eigen::Vector2d& v) {
    return {v.x(), v.y()};
}
} // namespace

LocalViewWidget::LocalViewWidget(QWidget* parent)
    : MapView(parent), scene_(new QGraphicsScene(this)) {
    setScene(scene_);
    setBackgroundBrush(QColor(250, 250, 246));
    connect(this, &MapView::sceneClicked, this, [this](QPointF p) { onClicked(p); });
    connect(this, &MapView::panFinished, this,
            [this](QPointF centre) { emit observationMoveRequested(centre); });
}

void LocalViewWidget::setRobotPose(const std::optional<Pose2>& robotMapPose) {
    robotPose_ = robotMapPose;
    placeRobot();
}

std::optional<Pose2> LocalViewWidget::intoView(const Pose2& robotMapPose) const {
    constexpr double kReach = 20.0; // m: beyond, the robot is out of this window's neighbourhood
    const LocalViewLight* best = nullptr;
    double bestD = kReach;
    for (const auto& l : view_.lights) {
        // The record's place in the robot map: the view pose carried back.
        const Eigen::Vector2d record = l.robot_to_view.inverse() * l.pose.t;
        if (const double d = (record - robotMapPose.t).norm(); d < bestD)
            bestD = d, best = &l;
    }
    if (!best)
        return std::nullopt;
    return best->robot_to_view * robotMapPose;
}

void LocalViewWidget::setActiveSegment(
    const std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& ends) {
    if (ends == activeEnds_)
        return;
    activeEnds_ = ends;
    placeActiveSegment();
}

void LocalViewWidget::placeActiveSegment() {
    delete active_;
    active_ = nullptr;
    activeInView_.reset();
    if (!activeEnds_)
        return;
    const Eigen::Vector2d d = activeEnds_->second - activeEnds_->first;
    const double heading = std::atan2(d.y(), d.x());
    const auto a = intoView(Pose2(activeEnds_->first, heading));
    const auto b = intoView(Pose2(activeEnds_->second, heading));
    if (!a || !b)
        return;
    activeInView_ = std::make_pair(QPointF(a->x(), a->y()), QPointF(b->x(), b->y()));
    auto* line = new QGraphicsLineItem(QLineF(activeInView_->first, activeInView_->second));
    QPen pen(palette::kRobot, 6.0, Qt::SolidLine, Qt::RoundCap);
    pen.setCosmetic(true);
    line->setPen(pen);
    line->setOpacity(0.6);
    line->setZValue(4);
    scene_->addItem(line);
    active_ = line;
}

void LocalViewWidget::placeRobot() {
    robotInView_.reset();
    if (robotPose_)
        robotInView_ = intoView(*robotPose_);
    if (!robotInView_) {
        if (robot_)
            robot_->setVisible(false);
        return;
    }
    if (!robot_) {
        robot_ = new RobotPoseItem(false);
        robot_->setZValue(10);
        scene_->addItem(robot_);
    }
    robot_->setVisible(true);
    robot_->setPose(robotInView_->x(), robotInView_->y(), robotInView_->theta);
}

void LocalViewWidget::setHighlightedLights(const std::vector<std::string>& userLights) {
    if (userLights == highlight_)
        return;
    highlight_ = userLights;
    placeHighlights();
}

std::vector<std::string> LocalViewWidget::highlightedLights() const {
    std::vector<std::string> out;
    for (const auto& [light, ring] : rings_)
        out.push_back(light);
    return out;
}

void LocalViewWidget::placeHighlights() {
    for (auto& [light, ring] : rings_)
        delete ring;
    rings_.clear();
    for (const auto& l : view_.lights)
        if (std::find(highlight_.begin(), highlight_.end(), l.user_light) != highlight_.end()) {
            auto* ring = scene_->addEllipse(l.pose.x() - 0.9, l.pose.y() - 0.9, 1.8, 1.8);
            QPen pen(LightsLayerItem::kHighlight, 3.0);
            pen.setCosmetic(true);
            ring->setPen(pen);
            ring->setBrush(QColor(255, 140, 0, 50));
            ring->setZValue(15);
            rings_.emplace_back(l.user_light, ring);
        }
}

void LocalViewWidget::showView(const LocalView& view, const InstanceGraph* graph,
                               const Route* route) {
    view_ = view;
    scene_->clear();
    robot_ = nullptr; // cleared with the scene; placeRobot() adds it again
    active_ = nullptr;
    rings_.clear();
    const QRectF frame(toQt(view.centre - view.half_size), toQt(view.centre + view.half_size));
    // Room to drag the window beyond its frame.
    scene_->setSceneRect(
        frame.adjusted(-frame.width(), -frame.height(), frame.width(), frame.height()));
    auto* border = scene_->addRect(frame);
    QPen framePen(palette::kRoute.darker(120), 1.5, Qt::DashLine);
    framePen.setCosmetic(true);
    border->setPen(framePen);

    for (const auto& line : view.trajectory) {
        std::vector<QPointF> pts;
        pts.reserve(line.size());
        for (const auto& p : line)
            pts.push_back(toQt(p));
        auto* item = new TrajectoryItem(std::move(pts));
        item->setPenWidth(2.0);
        scene_->addItem(item);
    }
    for (const auto& l : view.lights) {
        auto* item = new LightItem(l.pose.x(), l.pose.y(), l.pose.theta, palette::kLight,
                                   QString::fromStdString(l.user_light));
        item->setToolTip(
            tr("%1 (record %2)")
                .arg(QString::fromStdString(l.user_light), QString::fromStdString(l.instance_id)));
        scene_->addItem(item);
    }
    if (graph && route) {
        std::optional<QPointF> previous;
        for (size_t i = 0; i < route->waypoints.size(); ++i) {
            const auto at = waypointInView(view, *graph, route->waypoints[i]);
            if (at) {
                if (previous) {
                    QPen pen(palette::kRoute, 2.5);
                    pen.setCosmetic(true);
                    scene_->addLine(QLineF(*previous, toQt(*at)), pen)->setZValue(18);
                }
                scene_->addItem(new WaypointDotItem(toQt(*at), static_cast<int>(i + 1)));
                previous = toQt(*at);
            } else {
                previous.reset();
            }
        }
    }
    if (frame != shownFrame_) {
        shownFrame_ = frame;
        fitInView(frame, Qt::KeepAspectRatio);
    }
    placeHighlights();
    placeRobot();
    placeActiveSegment();
}

std::optional<QPointF> LocalViewWidget::lightPosition(const std::string& userLight) const {
    for (const auto& l : view_.lights)
        if (l.user_light == userLight)
            return toQt(l.pose.t);
    return std::nullopt;
}

void LocalViewWidget::resizeEvent(QResizeEvent* event) {
    MapView::resizeEvent(event);
    if (!shownFrame_.isEmpty())
        fitInView(shownFrame_, Qt::KeepAspectRatio);
}

void LocalViewWidget::onClicked(QPointF scenePos) {
    if (auto wp = waypointAtClick(view_, Eigen::Vector2d(scenePos.x(), scenePos.y())))
        emit waypointRequested(*wp);
}

} // namespace waymark::widgets
