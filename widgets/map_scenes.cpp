#include "map_scenes.hpp"

#include "lights_layer_item.hpp"
#include "map_items.hpp"
#include "trajectory_item.hpp"
#include <QGraphicsEllipseItem>
#include <QGraphicsPolygonItem>
#include <QGraphicsSimpleTextItem>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include <QGraphicsPathItem>
#include <QPainterPath>
#include <QPen>

#include <map>
#include <set>

namespace waymark::widgets {

namespace {

// Room to pan around the content, metres.
constexpr double kPanMargin = 60.0;

QGraphicsPathItem* makePolyline(const std::vector<QPointF>& points, const QColor& color,
                                double width, Qt::PenStyle style = Qt::SolidLine) {
    QPainterPath path;
    for (size_t i = 0; i < points.size(); ++i) {
        if (i == 0)
            path.moveTo(points[i]);
        else
            path.lineTo(points[i]);
    }
    auto* item = new QGraphicsPathItem(path);
    QPen pen(color, width, style, Qt::RoundCap, Qt::RoundJoin);
    pen.setCosmetic(true);
    item->setPen(pen);
    item->setZValue(18);
    return item;
}

QRectF contentRect(const QGraphicsScene& scene) {
    QRectF r = scene.itemsBoundingRect();
    return r.adjusted(-kPanMargin, -kPanMargin, kPanMargin, kPanMargin);
}

} // namespace

std::vector<QPointF> trajectoryPoints(const std::vector<TrajectoryPoint>& rows) {
    std::vector<QPointF> out;
    out.reserve(rows.size());
    for (const auto& r : rows)
        out.emplace_back(r.pose.x(), r.pose.y());
    return out;
}

// --- UserMapScene

UserMapScene::UserMapScene(QObject* parent) : QGraphicsScene(parent) {
    // Items under half a pixel are skipped before paint is called: a zoomed-out map of
    // 16k lights spent 12 ms a frame visiting items that draw nothing.
    setMinimumRenderSize(0.5);
    frame_ = new LocalViewFrameItem;
    frame_->setVisible(false);
    addItem(frame_);
    robot_ = new RobotPoseItem(false);
    robot_->setVisible(false);
    addItem(robot_);
}

void UserMapScene::clearLayer(std::vector<QGraphicsItem*>& layer) {
    for (QGraphicsItem* item : layer)
        delete item;
    layer.clear();
}

void UserMapScene::updateSceneRect() {
    setSceneRect(contentRect(*this));
}

void UserMapScene::setMaps(const UserMap* user, const RobotMap* robot) {
    delete trajectory_;
    trajectory_ = nullptr;
    delete lights_;
    lights_ = nullptr;
    if (user) {
        trajectory_ = new TrajectoryItem(trajectoryPoints(user->trajectory));
        addItem(trajectory_);
        std::vector<LightMark> marks;
        marks.reserve(user->lights.size());
        for (const auto& l : user->lights) {
            QString label = QString::fromStdString(l.id);
            std::set<std::string> crossings;
            if (robot) {
                for (const auto& inst : l.instances)
                    if (const auto* r = robot->findLight(inst); r && r->crossing)
                        crossings.insert(*r->crossing);
            }
            for (const auto& c : crossings)
                label += QStringLiteral(" [%1]").arg(QString::fromStdString(c));
            marks.push_back({QPointF(l.pose.x(), l.pose.y()), l.pose.theta,
                             l.instances.size() > 1 ? palette::kRepeatedLight : palette::kLight,
                             label});
        }
        lights_ = new LightsLayerItem(std::move(marks));
        addItem(lights_);
    }
    updateSceneRect();
}

void UserMapScene::setRoute(const std::vector<QPointF>& waypoints) {
    clearLayer(route_);
    if (waypoints.size() > 1) {
        auto* line = makePolyline(waypoints, palette::kRoute, 2.5, Qt::DashLine);
        addItem(line);
        route_.push_back(line);
    }
    for (size_t i = 0; i < waypoints.size(); ++i) {
        auto* blob = new FuzzyWaypointItem(waypoints[i], static_cast<int>(i + 1));
        addItem(blob);
        route_.push_back(blob);
    }
}

void UserMapScene::setJumps(const std::vector<QPointF>& places) {
    clearLayer(jumps_);
    for (const QPointF& p : places) {
        auto* item = new JumpMarkerItem(p, p);
        addItem(item);
        jumps_.push_back(item);
    }
}

void UserMapScene::setActiveSegment(const std::optional<std::pair<QPointF, QPointF>>& ends) {
    if (ends == activeEnds_ && (active_ != nullptr) == ends.has_value())
        return;
    activeEnds_ = ends;
    delete active_;
    active_ = nullptr;
    if (!ends)
        return;
    auto* line = makePolyline({ends->first, ends->second}, palette::kRobot, 6.0);
    line->setOpacity(0.6);
    line->setZValue(5);
    addItem(line);
    active_ = line;
}

namespace {

// Replaces `layer` (items of `scene`) with a marker and a name label per robot at `poses`.
void drawFleet(QGraphicsScene& scene, std::vector<QGraphicsItem*>& layer,
               const std::vector<std::pair<QString, Pose2>>& poses) {
    for (QGraphicsItem* item : layer)
        delete item;
    layer.clear();
    for (size_t i = 0; i < poses.size(); ++i) {
        const auto& [name, pose] = poses[i];
        // Robots standing together: their labels stack instead of overprinting.
        int below = 0;
        for (size_t j = 0; j < i; ++j)
            below += (poses[j].second.t - pose.t).norm() < 1.0;
        auto* marker = new RobotPoseItem(false);
        marker->setPose(pose.x(), pose.y(), pose.theta);
        marker->setZValue(55);
        scene.addItem(marker);
        // The label keeps its size on screen, beside the marker, upright in the y-up view.
        auto* label = new QGraphicsSimpleTextItem(name);
        label->setFlag(QGraphicsItem::ItemIgnoresTransformations, true);
        label->setPos(pose.x() + 0.4, pose.y() + 0.4);
        label->setTransform(QTransform::fromTranslate(0, 14.0 * below));
        label->setBrush(QColor(20, 20, 20));
        label->setZValue(56);
        scene.addItem(label);
        layer.push_back(marker);
        layer.push_back(label);
    }
}

} // namespace

void UserMapScene::setFleetPoses(const std::vector<std::pair<QString, Pose2>>& poses) {
    drawFleet(*this, fleet_, poses);
}

void UserMapScene::setRobotPose(const std::optional<Pose2>& pose) {
    robot_->setVisible(pose.has_value());
    if (pose)
        robot_->setPose(pose->x(), pose->y(), pose->theta);
}

// --- RobotMapScene

RobotMapScene::RobotMapScene(QObject* parent) : QGraphicsScene(parent) {
    // Items under half a pixel are skipped before paint is called: a zoomed-out map of
    // 16k lights spent 12 ms a frame visiting items that draw nothing.
    setMinimumRenderSize(0.5);
    ghost_ = new RobotPoseItem(true);
    ghost_->setVisible(false);
    addItem(ghost_);
    pose_ = new RobotPoseItem(false);
    pose_->setVisible(false);
    addItem(pose_);
}

void RobotMapScene::updateSceneRect() {
    setSceneRect(contentRect(*this));
}

void RobotMapScene::setMaps(const RobotMap* robot, const UserMap* user) {
    robot_ = robot;
    delete trajectory_;
    trajectory_ = nullptr;
    delete lights_;
    lights_ = nullptr;
    setMission(nullptr);
    setLocalViewRecords({}, std::nullopt);
    if (robot) {
        trajectory_ = new TrajectoryItem(trajectoryPoints(robot->trajectory));
        trajectory_->setColor(QColor(120, 120, 120));
        addItem(trajectory_);
        std::set<std::string> repeated;
        if (user)
            for (const auto& l : user->lights)
                if (l.instances.size() > 1)
                    repeated.insert(l.instances.begin(), l.instances.end());
        std::vector<LightMark> marks;
        marks.reserve(robot->lights.size());
        for (const auto& l : robot->lights) {
            QString label = QString::fromStdString(l.id);
            if (l.crossing)
                label += QStringLiteral(" [%1]").arg(QString::fromStdString(*l.crossing));
            marks.push_back({QPointF(l.pose.x(), l.pose.y()), l.pose.theta,
                             repeated.count(l.id) ? palette::kRepeatedLight : palette::kLight,
                             label});
        }
        lights_ = new LightsLayerItem(std::move(marks));
        addItem(lights_);
    }
    updateSceneRect();
}

void RobotMapScene::setMission(const Mission* mission, const RouteHealth* health) {
    for (QGraphicsItem* item : mission_)
        delete item;
    mission_.clear();
    warnings_ = 0;
    active_ = nullptr; // deleted with the mission's items
    mission_ptr_ = mission && robot_ ? mission : nullptr;
    if (!mission || !robot_)
        return;
    // Under the route: a wide red band along each segment the robot drives too long blind.
    if (health)
        for (const SegmentHealth& h : health->segments)
            if (h.warning && h.step < mission->steps.size())
                if (const auto* s = std::get_if<SegmentStep>(&mission->steps[h.step])) {
                    auto* band = makePolyline(
                        {QPointF(s->from.x(), s->from.y()), QPointF(s->to.x(), s->to.y())},
                        palette::kWarning, 9.0);
                    band->setOpacity(0.55);
                    band->setToolTip(QObject::tr("%1 m without a mapped light (limit %2 m)")
                                         .arg(h.longest_gap, 0, 'f', 1)
                                         .arg(health->gap_limit, 0, 'f', 0));
                    addItem(band);
                    mission_.push_back(band);
                    ++warnings_;
                }
    std::vector<QPointF> run;
    auto flush = [&] {
        if (run.size() > 1) {
            auto* line = makePolyline(run, palette::kRoute, 3.0);
            addItem(line);
            mission_.push_back(line);
        }
        run.clear();
    };
    for (const auto& step : mission->steps) {
        if (const auto* s = std::get_if<SegmentStep>(&step)) {
            const QPointF a(s->from.x(), s->from.y()), b(s->to.x(), s->to.y());
            if (run.empty() || run.back() != a) {
                flush();
                run.push_back(a);
            }
            run.push_back(b);
            if (s->waypoint) {
                auto* dot = new WaypointDotItem(b, *s->waypoint + 1);
                addItem(dot);
                mission_.push_back(dot);
            }
        } else if (const auto* j = std::get_if<JumpStep>(&step)) {
            flush();
            const auto* a = robot_->findLight(j->from_light);
            const auto* b = robot_->findLight(j->to_light);
            if (a && b) {
                auto* marker = new JumpMarkerItem(QPointF(a->pose.x(), a->pose.y()),
                                                  QPointF(b->pose.x(), b->pose.y()));
                addItem(marker);
                mission_.push_back(marker);
            }
        }
    }
    flush();
    // The start of the mission: waypoint 1.
    for (const auto& step : mission->steps)
        if (const auto* s = std::get_if<SegmentStep>(&step)) {
            auto* dot = new WaypointDotItem(QPointF(s->from.x(), s->from.y()), 1);
            addItem(dot);
            mission_.push_back(dot);
            break;
        }
}

void RobotMapScene::setActiveStep(const std::optional<size_t>& step) {
    if (step == activeStep_ && (active_ != nullptr) == step.has_value())
        return;
    activeStep_ = step;
    if (active_) {
        mission_.erase(std::remove(mission_.begin(), mission_.end(), active_), mission_.end());
        delete active_;
        active_ = nullptr;
    }
    if (!step || !mission_ptr_ || *step >= mission_ptr_->steps.size())
        return;
    if (const auto* s = std::get_if<SegmentStep>(&mission_ptr_->steps[*step])) {
        auto* line =
            makePolyline({QPointF(s->from.x(), s->from.y()), QPointF(s->to.x(), s->to.y())},
                         palette::kRobot, 6.0);
        line->setZValue(5);
        addItem(line);
        mission_.push_back(line); // cleared with the mission
        active_ = line;
    }
}

void RobotMapScene::setLocalViewRecords(const std::vector<QPointF>& records,
                                        const std::optional<QPointF>& anchor) {
    delete localOutline_;
    localOutline_ = nullptr;
    delete localAnchor_;
    localAnchor_ = nullptr;
    if (!records.empty()) {
        // The convex hull of the records, grown by a margin: one outline however distorted.
        std::vector<cv::Point2f> pts;
        for (const QPointF& p : records)
            pts.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
        std::vector<cv::Point2f> hull;
        cv::convexHull(pts, hull);
        QPolygonF poly;
        QPointF c(0, 0);
        for (const auto& h : hull)
            c += QPointF(h.x, h.y) / static_cast<double>(hull.size());
        for (const auto& h : hull) {
            const QPointF p(h.x, h.y);
            const QPointF d = p - c;
            const double n = std::hypot(d.x(), d.y());
            poly << (n > 1e-9 ? p + d / n * 1.0 : p); // 1 m outside the outermost records
        }
        auto* outline = new QGraphicsPolygonItem(poly);
        QPen pen(QColor(21, 101, 192), 2.0, Qt::DashLine);
        pen.setCosmetic(true);
        outline->setPen(pen);
        outline->setBrush(QColor(21, 101, 192, 24));
        outline->setZValue(-1); // under the lights
        outline->setToolTip(QObject::tr("The local view's window in the robot map"));
        addItem(outline);
        localOutline_ = outline;
    }
    if (anchor) {
        auto* ring = new QGraphicsEllipseItem(anchor->x() - 0.8, anchor->y() - 0.8, 1.6, 1.6);
        QPen pen(QColor(21, 101, 192), 2.5);
        pen.setCosmetic(true);
        ring->setPen(pen);
        addItem(ring);
        localAnchor_ = ring;
    }
}

void RobotMapScene::setFleetPoses(const std::vector<std::pair<QString, Pose2>>& poses) {
    drawFleet(*this, fleet_, poses);
}

void RobotMapScene::setRobotPose(const std::optional<Pose2>& estimate,
                                 const std::optional<Pose2>& truth) {
    pose_->setVisible(estimate.has_value());
    if (estimate)
        pose_->setPose(estimate->x(), estimate->y(), estimate->theta);
    ghost_->setVisible(truth.has_value());
    if (truth)
        ghost_->setPose(truth->x(), truth->y(), truth->theta);
}

} // namespace waymark::widgets
