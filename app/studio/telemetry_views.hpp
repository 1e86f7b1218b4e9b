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
    const ProjectDocument* doc;
    const RobotConsole* console;
    RobotMapDock* robotMap;
    MarkerMapDock* markerMap;
    TopoMapDock* topoMap;
    widgets::LocalViewWidget* localView;
    widgets::UserMapScene* userMap;
    widgets::TelemetryPlot* plot;
};

// Shows telemetry `e` in every view of `v`: the robot in the three maps and the local view,
// the step being driven, the topological belief and the plot's samples.
void showTelemetry(const protocol::TelemetryEvent& e, const TelemetryViews& v);

} // namespace waymark::studio
