#include "undo_commands.hpp"

#include <QCoreApplication>

namespace waymark::studio {

namespace {

Route& currentRoute(EditState& s) {
    return s.routes.at(static_cast<size_t>(s.current_route));
}

// Re-anchors waypoints on the lights of `user` that hold their records.
void remapWaypoints(std::vector<Route>& routes, const UserMap* before, const UserMap& after) {
    for (auto& r : routes)
        for (auto& w : r.waypoints) {
            std::optional<std::string> record = w.instance;
            if (!record && before)
                if (const auto* l = before->findLight(w.light); l && !l->instances.empty())
                    record = l->instances.front();
            if (record)
                if (const auto* l = after.lightOfInstance(*record))
                    w.light = l->id;
        }
}

} // namespace

EditStateCommand::EditStateCommand(ProjectDocument* doc, EditState after, const QString& text)
    : doc_(doc), before_(doc->state()), after_(std::move(after)) {
    setText(text);
}

void EditStateCommand::redo() {
    doc_->applyState(after_);
}
void EditStateCommand::undo() {
    doc_->applyState(before_);
}

AddWaypointCommand::AddWaypointCommand(ProjectDocument* doc, const Waypoint& waypoint)
    : EditStateCommand(doc, doc->state(),
                       QCoreApplication::translate("UndoCommands", "Add waypoint")) {
    currentRoute(after_).waypoints.push_back(waypoint);
}

SetWaypointOffsetCommand::SetWaypointOffsetCommand(ProjectDocument* doc, int row,
                                                   const Eigen::Vector2d& offset)
    : EditStateCommand(
          doc, doc->state(),
          QCoreApplication::translate("UndoCommands", "Move waypoint %1").arg(row + 1)),
      route_(doc->currentRouteIndex()), row_(row) {
    currentRoute(after_).waypoints.at(static_cast<size_t>(row)).offset = offset;
}

bool SetWaypointOffsetCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetWaypointOffsetCommand*>(other);
    if (o->route_ != route_ || o->row_ != row_)
        return false;
    after_ = o->after_;
    return true;
}

DeleteWaypointCommand::DeleteWaypointCommand(ProjectDocument* doc, int row)
    : EditStateCommand(
          doc, doc->state(),
          QCoreApplication::translate("UndoCommands", "Delete waypoint %1").arg(row + 1)) {
    auto& w = currentRoute(after_).waypoints;
    w.erase(w.begin() + row);
}

MoveWaypointCommand::MoveWaypointCommand(ProjectDocument* doc, int from, int to)
    : EditStateCommand(doc, doc->state(),
                       QCoreApplication::translate("UndoCommands", "Reorder waypoints")) {
    auto& w = currentRoute(after_).waypoints;
    const Waypoint moved = w.at(static_cast<size_t>(from));
    w.erase(w.begin() + from);
    w.insert(w.begin() + to, moved);
}

RenameRouteCommand::RenameRouteCommand(ProjectDocument* doc, const QString& name)
    : EditStateCommand(doc, doc->state(),
                       QCoreApplication::translate("UndoCommands", "Rename route")) {
    currentRoute(after_).name = name.toStdString();
}

AddRouteCommand::AddRouteCommand(ProjectDocument* doc, const QString& name)
    : EditStateCommand(doc, doc->state(),
                       QCoreApplication::translate("UndoCommands", "Add route")) {
    after_.routes.push_back(Route{name.toStdString(), {}});
    after_.current_route = static_cast<int>(after_.routes.size()) - 1;
}

AddRobotCommand::AddRobotCommand(ProjectDocument* doc, const ProjectRobot& robot)
    : EditStateCommand(doc, doc->state(),
                       QCoreApplication::translate("UndoCommands", "Add robot %1")
                           .arg(QString::fromStdString(robot.name))) {
    after_.robots.push_back(robot);
}

RemoveRobotCommand::RemoveRobotCommand(ProjectDocument* doc, int index)
    : EditStateCommand(doc, doc->state(),
                       QCoreApplication::translate("UndoCommands", "Remove robot %1")
                           .arg(QString::fromStdString(doc->robots()[size_t(index)].name))) {
    after_.robots.erase(after_.robots.begin() + index);
}

DeleteRouteCommand::DeleteRouteCommand(ProjectDocument* doc, int index)
    : EditStateCommand(doc, doc->state(),
                       QCoreApplication::translate("UndoCommands", "Delete route")) {
    after_.routes.erase(after_.routes.begin() + index);
    after_.current_route = std::clamp(after_.current_route, 0,
                                      std::max(0, static_cast<int>(after_.routes.size()) - 1));
}

LoopPairsCommand::LoopPairsCommand(ProjectDocument* doc, std::vector<CyclePair> pairs,
                                   const QString& text)
    : EditStateCommand(doc, doc->state(), text) {
    after_.loop_pairs = std::move(pairs);
    if (after_.robot) {
        auto user = std::make_shared<UserMap>(
            ProjectDocument::computeUserMap(*after_.robot, after_.loop_pairs));
        remapWaypoints(after_.routes, before_.user.get(), *user);
        after_.user = std::move(user);
    }
}

ReplaceMapsCommand::ReplaceMapsCommand(ProjectDocument* doc, const RobotMap& robot)
    : EditStateCommand(doc, doc->state(),
                       QCoreApplication::translate("UndoCommands", "Use learned map")) {
    const bool sameMap = before_.robot && before_.robot->map_id == robot.map_id;
    after_.robot = std::make_shared<RobotMap>(robot);
    if (!sameMap) {
        after_.loop_pairs.clear();
        after_.routes = {
            Route{QCoreApplication::translate("UndoCommands", "Route 1").toStdString(), {}}};
        after_.current_route = 0;
    }
    after_.user = std::make_shared<UserMap>(
        ProjectDocument::computeUserMap(*after_.robot, after_.loop_pairs));
    if (sameMap)
        remapWaypoints(after_.routes, before_.user.get(), *after_.user);
}

SetMarkerMapCommand::SetMarkerMapCommand(ProjectDocument* doc, const MarkerMap& map,
                                         const std::string& origin)
    : EditStateCommand(doc, doc->state(),
                       QCoreApplication::translate("UndoCommands", "Set marker map")) {
    after_.marker = std::make_shared<MarkerMap>(map);
    after_.marker_origin = origin;
}

SetTopoMapCommand::SetTopoMapCommand(ProjectDocument* doc, const TopoMap& map,
                                     const std::string& mapId, const std::string& origin)
    : EditStateCommand(doc, doc->state(),
                       QCoreApplication::translate("UndoCommands", "Set topological map")) {
    auto topo = std::make_shared<ProjectTopoMap>(ProjectTopoMap{map, mapId, {}});
    for (int n = 0; n < int(map.nodes.size()); ++n)
        topo->robot_labels.push_back(map.label(n));
    after_.topo = std::move(topo);
    after_.topo_origin = origin;
}

RenameTopoNodeCommand::RenameTopoNodeCommand(ProjectDocument* doc, int node,
                                             const std::string& name)
    : EditStateCommand(doc, doc->state(),
                       QCoreApplication::translate("UndoCommands", "Rename node %1")
                           .arg(QString::fromStdString(doc->topoMap()->map.label(node)))) {
    auto renamed = std::make_shared<ProjectTopoMap>(*doc->topoMap());
    renamed->map.nodes.at(size_t(node)).name = name;
    after_.topo = std::move(renamed);
}

} // namespace waymark::studio
