#include "document_views.hpp"

#include "project_document.hpp"

#include "local_view_widget.hpp"
#include "map_items.hpp"
#include "map_scenes.hpp"
#include "map_view.hpp"

#include <QTimer>

namespace waymark::studio {

DocumentViews::DocumentViews(ProjectDocument* doc, widgets::MapView* userView,
                             widgets::UserMapScene* userScene, widgets::LocalViewWidget* localView,
                             widgets::RobotMapScene* robotScene, QObject* parent)
    : QObject(parent), doc_(doc), userView_(userView), userScene_(userScene), localView_(localView),
      robotScene_(robotScene) {
    connect(doc_, &ProjectDocument::mapsChanged, this, &DocumentViews::refreshMaps);
    connect(doc_, &ProjectDocument::routesChanged, this, &DocumentViews::refreshRoute);
    connect(doc_, &ProjectDocument::missionChanged, this, &DocumentViews::refreshJumps);
    connect(doc_, &ProjectDocument::localViewChanged, this, &DocumentViews::refreshLocalView);
}

void DocumentViews::refreshAll() {
    refreshMaps();
    refreshRoute();
    refreshJumps();
    refreshLocalView();
}

void DocumentViews::refreshMaps() {
    userScene_->setMaps(doc_->userMap(), doc_->robotMap());
    refreshLocalViewOutline(); // the robot map's scene was rebuilt
    // A new map is fitted; the same map redrawn (a loop pair, undo) keeps the user's zoom.
    const std::string id = doc_->robotMap() ? doc_->robotMap()->map_id : std::string();
    if (id != fittedMapId_)
        userView_->fitToContent();
    else
        userView_->refitUnlessZoomed();
    fittedMapId_ = id;
    // Once more after the layout settled (docks may still be resizing).
    QTimer::singleShot(0, this, [this] { userView_->refitUnlessZoomed(); });
}

void DocumentViews::refreshRoute() {
    const Route* route = doc_->currentRoute();
    std::vector<QPointF> points;
    if (route)
        for (const auto& w : route->waypoints)
            if (auto p = doc_->waypointOnUserMap(w))
                points.push_back(*p);
    userScene_->setRoute(points);
    localView_->showView(doc_->localView(), doc_->graph(), route);
}

void DocumentViews::refreshJumps() {
    const auto& mission = doc_->mission();
    std::vector<QPointF> jumps;
    if (mission && doc_->userMap())
        for (const auto& step : mission->steps)
            if (const auto* j = std::get_if<JumpStep>(&step))
                if (const auto* l = doc_->userMap()->lightOfInstance(j->from_light))
                    jumps.emplace_back(l->pose.x(), l->pose.y());
    userScene_->setJumps(jumps);
}

void DocumentViews::refreshLocalView() {
    const LocalView& v = doc_->localView();
    userScene_->frame()->setVisible(doc_->userMap() != nullptr);
    userScene_->frame()->setFrame(QPointF(v.centre.x(), v.centre.y()),
                                  QSizeF(v.half_size.x(), v.half_size.y()));
    localView_->showView(v, doc_->graph(), doc_->currentRoute());
    refreshLocalViewOutline();
}

void DocumentViews::refreshLocalViewOutline() {
    // The local view's window, seen in the robot map: the records it shows, and its anchor.
    const LocalView& v = doc_->localView();
    std::vector<QPointF> records;
    std::optional<QPointF> anchor;
    if (const RobotMap* robot = doc_->robotMap())
        for (const LocalViewLight& l : v.lights)
            if (const RobotMapLight* r = robot->findLight(l.instance_id)) {
                records.emplace_back(r->pose.x(), r->pose.y());
                if (l.instance_id == v.anchor_instance)
                    anchor = records.back();
            }
    robotScene_->setLocalViewRecords(records, anchor);
}

} // namespace waymark::studio
