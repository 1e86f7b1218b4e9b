#pragma once

#include "protocol/messages.hpp"

namespace waymark::widgets {
class LocalViewWidget;
class TelemetryPlot;
class UserMapScene;
} // namespace waymark::widgets

namespace waymark::studio {

class MarkerMapDock;
class ProjectDocument;
class RobotConsole;
class RobotMapDock;
class TopoMapDock;

// Every place the studio shows the robot live; the document and the console say which mission
// is the document's own (its step is highlighted) and where the robot is on the user map.
struct TelemetryViews {
    ProjectDocument* doc; // read, and its local view moved to follow the robot
    bool followRobot;     // View → Follow the robot: the local view keeps the robot in it
    const RobotConsole* console;
    RobotMapDock* robotMap;
    MarkerMapDock* markerMap;
    TopoMapDock* topoMap;
    widgets::LocalViewWidget* localView;
    widgets::UserMapScene* userMap;
    widgets::TelemetryPlot* plot;
};

// Shows telemetry `e` in every view of `v`: the robot in the three maps and the local view,
// the segment being driven in all three, the topological belief and the plot's samples. With
// followRobot, a navigating robot about to leave the local view's window recentres it.
void showTelemetry(const protocol::TelemetryEvent& e, const TelemetryViews& v);

} // namespace waymark::studio
