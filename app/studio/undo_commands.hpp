#pragma once

#include "project_document.hpp"

#include <QUndoCommand>

namespace waymark::studio {

// An edit of the project as the states before and after it; redo and undo install one or the
// other. The subclasses below say what each edit is and build its "after" state.
class EditStateCommand : public QUndoCommand {
  public:
    EditStateCommand(ProjectDocument* doc, EditState after, const QString& text);
    void redo() override;
    void undo() override;

  protected:
    ProjectDocument* doc_;
    EditState before_, after_;
};

class AddWaypointCommand : public EditStateCommand {
  public:
    AddWaypointCommand(ProjectDocument* doc, const Waypoint& waypoint);
};

// Successive edits of one waypoint's offset merge into one step.
class SetWaypointOffsetCommand : public EditStateCommand {
  public:
    SetWaypointOffsetCommand(ProjectDocument* doc, int row, const Eigen::Vector2d& offset);
    int id() const override { return 1; }
    bool mergeWith(const QUndoCommand* other) override;

  private:
    int route_, row_;
};

class DeleteWaypointCommand : public EditStateCommand {
  public:
    DeleteWaypointCommand(ProjectDocument* doc, int row);
};

class MoveWaypointCommand : public EditStateCommand {
  public:
    MoveWaypointCommand(ProjectDocument* doc, int from, int to);
};

class RenameRouteCommand : public EditStateCommand {
  public:
    RenameRouteCommand(ProjectDocument* doc, const QString& name);
};

class AddRouteCommand : public EditStateCommand {
  public:
    AddRouteCommand(ProjectDocument* doc, const QString& name);
};

class AddRobotCommand : public EditStateCommand {
  public:
    AddRobotCommand(ProjectDocument* doc, const ProjectRobot& robot);
};

class RemoveRobotCommand : public EditStateCommand {
  public:
    RemoveRobotCommand(ProjectDocument* doc, int index);
};

class DeleteRouteCommand : public EditStateCommand {
  public:
    DeleteRouteCommand(ProjectDocument* doc, int index);
};

// Adding or removing a loop pair recomputes the user map (closeLoops over the crossing cycles
// and the pairs); waypoints follow their records onto the new user lights.
class LoopPairsCommand : public EditStateCommand {
  public:
    // Throws std::invalid_argument when the pairs cannot be closed.
    LoopPairsCommand(ProjectDocument* doc, std::vector<CyclePair> pairs, const QString& text);
};

// A newly learned robot map replaces the maps; routes of the old map are kept only when the map
// is the same.
class ReplaceMapsCommand : public EditStateCommand {
  public:
    ReplaceMapsCommand(ProjectDocument* doc, const RobotMap& robot);
};

// The marker map is replaced (opened from a file or learned by the robot); the lights maps and
// routes stay.
class SetMarkerMapCommand : public EditStateCommand {
  public:
    SetMarkerMapCommand(ProjectDocument* doc, const MarkerMap& map, const std::string& origin);
};

// The topological map is replaced (opened from a file or learned by the robot); the robot
// knows its nodes by the labels they have now.
class SetTopoMapCommand : public EditStateCommand {
  public:
    SetTopoMapCommand(ProjectDocument* doc, const TopoMap& map, const std::string& mapId,
                      const std::string& origin);
};

// A node of the project's topological map is named (or its name cleared).
class RenameTopoNodeCommand : public EditStateCommand {
  public:
    RenameTopoNodeCommand(ProjectDocument* doc, int node, const std::string& name);
};

} // namespace waymark::studio
