#include "project_document.hpp"

#include "route/geojson_export.hpp"
#include "route/route_health.hpp"

#include <nlohmann/json.hpp>

#include "base/input_error.hpp"
#include "lights/user_map_builder.hpp"
#include "route/route_conversion.hpp"
#include "undo_commands.hpp"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <limits>

namespace waymark::studio {

namespace {
// Writes `text` to `path` through a temporary renamed over it (QSaveFile); returns why it
// failed, empty on success.
QString writeAtomically(const QString& path, const std::string& text) {
    QSaveFile file(path);
    if (file.open(QIODevice::WriteOnly) &&
        file.write(text.data(), static_cast<qint64>(text.size())) ==
            static_cast<qint64>(text.size()) &&
        file.commit())
        return {};
    return file.errorString();
}
} // namespace

ProjectDocument::ProjectDocument(QObject* parent) : QObject(parent) {
    connect(&undo_, &QUndoStack::cleanChanged, this,
            [this](bool clean) { emit modifiedChanged(!clean); });
    newProject();
}

ProjectDocument::~ProjectDocument() = default;

const Route* ProjectDocument::currentRoute() const {
    const int k = state_.current_route;
    if (k < 0 || k >= static_cast<int>(state_.routes.size()))
        return nullptr;
    return &state_.routes[static_cast<size_t>(k)];
}

void ProjectDocument::newProject() {
    undo_.clear();
    view_ = {};
    path_.clear();
    applyState(EditState{});
    undo_.setClean();
    emit filePathChanged(path_);
    emit localViewChanged();
}

bool ProjectDocument::open(const QString& path, QString* error) {
    QFile file(path);
    const std::string source = QFileInfo(path).fileName().toStdString();
    if (!file.open(QIODevice::ReadOnly)) {
        if (error)
            *error = tr("%1: cannot open: %2").arg(path, file.errorString());
        return false;
    }
    const QByteArray bytes = file.readAll();
    ProjectData data;
    try {
        data = parseProject(bytes.toStdString(), source);
    } catch (const InputError& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    } catch (const std::exception& e) {
        if (error)
            *error = tr("%1: %2").arg(QString::fromStdString(source), QString::fromUtf8(e.what()));
        return false;
    }
    // Build everything first, so that a failure leaves the open project as it was.
    EditState s;
    if (data.robot)
        s.robot = std::make_shared<RobotMap>(std::move(*data.robot));
    if (data.user)
        s.user = std::make_shared<UserMap>(std::move(*data.user));
    if (s.robot && !s.user) {
        try {
            s.user = std::make_shared<UserMap>(computeUserMap(*s.robot, data.loop_pairs));
        } catch (const std::exception& e) {
            if (error)
                *error = tr("%1: /loop_pairs: %2")
                             .arg(QString::fromStdString(source), QString::fromUtf8(e.what()));
            return false;
        }
    }
    if (s.robot && s.user) {
        try {
            InstanceGraph check(*s.robot, *s.user);
        } catch (const std::exception& e) {
            if (error)
                *error = tr("%1: /user_map: %2")
                             .arg(QString::fromStdString(source), QString::fromUtf8(e.what()));
            return false;
        }
    }
    s.loop_pairs = std::move(data.loop_pairs);
    s.robots = std::move(data.robots);
    s.routes = std::move(data.routes);
    s.current_route = data.current_route;
    if (data.marker_map) {
        s.marker = std::make_shared<MarkerMap>(std::move(*data.marker_map));
        s.marker_origin = QFileInfo(path).fileName().toStdString();
    }
    if (data.topo_map) {
        s.topo = std::make_shared<ProjectTopoMap>(std::move(*data.topo_map));
        s.topo_origin = QFileInfo(path).fileName().toStdString();
    }
    undo_.clear();
    view_ = data.view;
    path_ = path;
    applyState(s);
    undo_.setClean();
    emit filePathChanged(path_);
    return true;
}

bool ProjectDocument::exportGeoJson(const QString& path, QString* error) const {
    if (!state_.user || !state_.robot) {
        if (error)
            *error = tr("Nothing to export: learn or open a map first");
        return false;
    }
    std::string text;
    try {
        text = waymark::exportGeoJson(*state_.robot, *state_.user, state_.routes).dump(1) + "\n";
    } catch (const std::exception& e) {
        if (error)
            *error = tr("Cannot export: %1").arg(QString::fromUtf8(e.what()));
        return false;
    }
    if (const QString why = writeAtomically(path, text); !why.isEmpty()) {
        if (error)
            *error = tr("%1: cannot export: %2").arg(path, why);
        return false;
    }
    return true;
}

bool ProjectDocument::save(const QString& path, QString* error) {
    ProjectData data;
    if (state_.robot)
        data.robot = *state_.robot;
    if (state_.user)
        data.user = *state_.user;
    data.loop_pairs = state_.loop_pairs;
    data.robots = state_.robots;
    data.routes = state_.routes;
    data.current_route = state_.current_route;
    data.view = view_;
    if (state_.marker)
        data.marker_map = *state_.marker;
    if (state_.topo)
        data.topo_map = *state_.topo;
    const std::string text = projectToJsonText(data);
    if (const QString why = writeAtomically(path, text); !why.isEmpty()) {
        if (error)
            *error = tr("%1: cannot save: %2").arg(path, why);
        return false;
    }
    path_ = path;
    undo_.setClean();
    emit filePathChanged(path_);
    return true;
}

UserMap ProjectDocument::computeUserMap(const RobotMap& robot,
                                        const std::vector<CyclePair>& pairs) {
    std::vector<CyclePair> all = cyclesFromCrossings(robot);
    all.insert(all.end(), pairs.begin(), pairs.end());
    return buildUserMap(robot, all);
}

// --- Derived data

void ProjectDocument::applyState(const EditState& state) {
    const bool maps = state.robot != state_.robot || state.user != state_.user ||
                      state.loop_pairs.size() != state_.loop_pairs.size();
    const bool marker = state.marker != state_.marker;
    const bool topo = state.topo != state_.topo;
    const bool robots = state.robots != state_.robots;
    state_ = state;
    if (state_.current_route >= static_cast<int>(state_.routes.size()))
        state_.current_route = std::max(0, static_cast<int>(state_.routes.size()) - 1);
    rebuildDerived(maps);
    if (marker)
        emit markerMapChanged();
    if (topo)
        emit topoMapChanged();
    if (robots)
        emit robotsChanged();
}

void ProjectDocument::rebuildDerived(bool maps) {
    if (maps) {
        graph_.reset();
        if (state_.robot && state_.user)
            graph_ = std::make_unique<InstanceGraph>(*state_.robot, *state_.user);
        if (state_.user && !state_.user->lights.empty() && view_.centre.isZero()) {
            view_.centre = state_.user->lights.front().pose.t;
        }
        emit mapsChanged();
        recomputeLocalView();
    }
    emit routesChanged();
    recomputeMission();
}

void ProjectDocument::recomputeLocalView() {
    if (!graph_) {
        // An empty view at the observation point (LocalView leaves its vectors uninitialized).
        LocalView empty;
        empty.centre = view_.centre;
        empty.half_size = view_.half_size;
        localView_ = std::move(empty);
    } else
        localView_ = computeLocalView(*graph_, *state_.robot, *state_.user, view_.centre,
                                      view_.half_size, view_.anchor_instance);
    emit localViewChanged();
}

void ProjectDocument::recomputeMission() {
    mission_.reset();
    health_.reset();
    conversionError_.clear();
    const Route* route = currentRoute();
    if (!state_.robot || !state_.user) {
        conversionError_ = tr("No map yet: learn one or open a project.");
    } else if (!route) {
        conversionError_ = tr("No route.");
    } else if (route->waypoints.size() < 2) {
        conversionError_ = tr("Route \"%1\": click at least two waypoints in the local view.")
                               .arg(QString::fromStdString(route->name));
    } else {
        try {
            mission_ = convertRoute(*route, *state_.robot, *state_.user);
            health_ = checkRouteHealth(*mission_, *state_.robot);
        } catch (const RouteError& e) {
            conversionError_ = tr("Cannot convert the route: %1").arg(QString::fromUtf8(e.what()));
        } catch (const std::exception& e) {
            conversionError_ = tr("Cannot convert the route: %1").arg(QString::fromUtf8(e.what()));
        }
    }
    emit missionChanged();
}

std::optional<QPointF> ProjectDocument::waypointOnUserMap(const Waypoint& w) const {
    if (!graph_)
        return std::nullopt;
    const UserLight* light = state_.user->findLight(w.light);
    if (!light || light->instances.empty())
        return std::nullopt;
    size_t k = graph_->indexOf(w.instance ? *w.instance : light->instances.front());
    if (k == InstanceGraph::npos)
        k = graph_->indexOf(light->instances.front());
    if (k == InstanceGraph::npos)
        return std::nullopt;
    const Eigen::Vector2d p = light->pose.t + graph_->toUserMap(k).rotation() * w.offset;
    return QPointF(p.x(), p.y());
}

std::string ProjectDocument::nearestRecord(const QPointF& point, double maxDistance) const {
    if (!state_.robot)
        return {};
    std::string best;
    double bestD = maxDistance;
    for (const auto& l : state_.robot->lights) {
        const double d = std::hypot(l.pose.x() - point.x(), l.pose.y() - point.y());
        if (d <= bestD)
            bestD = d, best = l.id;
    }
    return best;
}

std::optional<Pose2> ProjectDocument::robotPoseOnUserMap(const Pose2& pose) const {
    if (!graph_)
        return std::nullopt;
    return waymark::robotPoseOnUserMap(*graph_, pose);
}

// --- Edits

void ProjectDocument::push(QUndoCommand* command) {
    undo_.push(command);
}

void ProjectDocument::addWaypoint(const Waypoint& waypoint) {
    if (!state_.user || !state_.user->findLight(waypoint.light))
        return;
    if (!currentRoute())
        push(new AddRouteCommand(this, tr("Route %1").arg(state_.routes.size() + 1)));
    push(new AddWaypointCommand(this, waypoint));
}

void ProjectDocument::setWaypointOffset(int row, const Eigen::Vector2d& offset) {
    const Route* r = currentRoute();
    if (!r || row < 0 || row >= static_cast<int>(r->waypoints.size()))
        return;
    if (r->waypoints[static_cast<size_t>(row)].offset == offset)
        return;
    push(new SetWaypointOffsetCommand(this, row, offset));
}

void ProjectDocument::deleteWaypoint(int row) {
    const Route* r = currentRoute();
    if (!r || row < 0 || row >= static_cast<int>(r->waypoints.size()))
        return;
    push(new DeleteWaypointCommand(this, row));
}

void ProjectDocument::moveWaypoint(int from, int to) {
    const Route* r = currentRoute();
    const int n = r ? static_cast<int>(r->waypoints.size()) : 0;
    if (from < 0 || from >= n || to < 0 || to >= n || from == to)
        return;
    push(new MoveWaypointCommand(this, from, to));
}

void ProjectDocument::renameRoute(const QString& name) {
    const Route* r = currentRoute();
    if (!r || name.trimmed().isEmpty() || r->name == name.toStdString())
        return;
    push(new RenameRouteCommand(this, name));
}

void ProjectDocument::addRoute(const QString& name) {
    if (name.trimmed().isEmpty())
        return;
    push(new AddRouteCommand(this, name));
}

void ProjectDocument::addRobot(const ProjectRobot& robot) {
    if (robot.name.empty() || robot.host.empty() || robot.port < 1 || robot.port > 65535)
        return;
    for (const auto& r : state_.robots)
        if (r.name == robot.name)
            return;
    push(new AddRobotCommand(this, robot));
}

void ProjectDocument::removeRobot(int index) {
    if (index < 0 || index >= static_cast<int>(state_.robots.size()))
        return;
    push(new RemoveRobotCommand(this, index));
}

void ProjectDocument::deleteRoute(int index) {
    if (index < 0 || index >= static_cast<int>(state_.routes.size()))
        return;
    push(new DeleteRouteCommand(this, index));
}

bool ProjectDocument::addLoopPair(const CyclePair& pair, QString* error) {
    if (!state_.robot) {
        if (error)
            *error = tr("No robot map.");
        return false;
    }
    if (pair.first == pair.second) {
        if (error)
            *error = tr("Pick two different light records.");
        return false;
    }
    std::vector<CyclePair> pairs = state_.loop_pairs;
    pairs.push_back(pair);
    try {
        push(new LoopPairsCommand(
            this, pairs,
            tr("Close loop %1–%2")
                .arg(QString::fromStdString(pair.first), QString::fromStdString(pair.second))));
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return false;
    }
    return true;
}

void ProjectDocument::removeLoopPair(int index) {
    if (index < 0 || index >= static_cast<int>(state_.loop_pairs.size()))
        return;
    std::vector<CyclePair> pairs = state_.loop_pairs;
    pairs.erase(pairs.begin() + index);
    try {
        push(new LoopPairsCommand(this, pairs, tr("Remove loop pair")));
    } catch (const std::exception&) {
        // Fewer pairs always close (the crossings alone did before).
    }
}

void ProjectDocument::setLearnedMap(const RobotMap& robot) {
    view_ = {};
    push(new ReplaceMapsCommand(this, robot));
}

void ProjectDocument::setMarkerMap(const MarkerMap& map, const std::string& origin) {
    push(new SetMarkerMapCommand(this, map, origin));
}

void ProjectDocument::setTopoMap(const TopoMap& map, const std::string& mapId,
                                 const std::string& origin) {
    push(new SetTopoMapCommand(this, map, mapId, origin));
}

bool ProjectDocument::renameTopoNode(int node, const QString& name, QString* error) {
    const TopoMap* map = state_.topo ? &state_.topo->map : nullptr;
    if (!map || node < 0 || node >= int(map->nodes.size()))
        return false;
    const std::string wanted = name.trimmed().toStdString();
    if (wanted == map->nodes[size_t(node)].name)
        return false;
    // Places name nodes by label: two nodes answering to one name would make them ambiguous.
    const int other = wanted.empty() ? -1 : map->findNode(wanted);
    if (other >= 0 && other != node) {
        if (error)
            *error = tr("Cannot name %1 “%2”: that is already the label of another node.")
                         .arg(QString::fromStdString(map->label(node)), name.trimmed());
        return false;
    }
    push(new RenameTopoNodeCommand(this, node, wanted));
    return true;
}

// --- Navigation

void ProjectDocument::setCurrentRoute(int index) {
    if (index < 0 || index >= static_cast<int>(state_.routes.size()) ||
        index == state_.current_route)
        return;
    state_.current_route = index;
    emit routesChanged();
    recomputeMission();
}

void ProjectDocument::setObservationPoint(const QPointF& centre) {
    view_.centre = Eigen::Vector2d(centre.x(), centre.y());
    // Keep looking through the same record while the anchor light stays the same.
    view_.anchor_instance = localView_.anchor_instance.empty()
                                ? std::nullopt
                                : std::optional<std::string>(localView_.anchor_instance);
    recomputeLocalView();
}

void ProjectDocument::setViewHalfSize(const QSizeF& halfSize) {
    if (halfSize.width() <= 0 || halfSize.height() <= 0)
        return;
    view_.half_size = Eigen::Vector2d(halfSize.width(), halfSize.height());
    recomputeLocalView();
}

} // namespace waymark::studio
