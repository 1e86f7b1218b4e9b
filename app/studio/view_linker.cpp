#include "view_linker.hpp"

#include "project_document.hpp"

#include "lights_layer_item.hpp"
#include "local_view_widget.hpp"
#include "map_scenes.hpp"
#include "map_view.hpp"

#include <algorithm>

namespace waymark::studio {

namespace {
constexpr double kHoverPx = 10.0; // how close to a light the cursor must be, in pixels
} // namespace

ViewLinker::ViewLinker(ProjectDocument* doc, widgets::MapView* userView,
                       widgets::UserMapScene* userScene, widgets::MapView* robotView,
                       widgets::RobotMapScene* robotScene, widgets::LocalViewWidget* localView,
                       QObject* parent)
    : QObject(parent), doc_(doc), userView_(userView), userScene_(userScene), robotView_(robotView),
      robotScene_(robotScene), localView_(localView) {
    connect(userView_, &widgets::MapView::sceneHovered, this, &ViewLinker::onUserHover);
    connect(robotView_, &widgets::MapView::sceneHovered, this, &ViewLinker::onRobotHover);
    connect(userView_, &widgets::MapView::hoverLeft, this, [this] { showSelection(); });
    connect(robotView_, &widgets::MapView::hoverLeft, this, [this] { showSelection(); });
    // New maps are drawn by new layers, without highlight, and the selection's ids may be
    // gone: apply the next one in full, from nothing selected.
    connect(doc_, &ProjectDocument::mapsChanged, this, [this] {
        applied_ = false;
        selection_ = {};
    });
}

void ViewLinker::onUserHover(QPointF p) {
    const widgets::LightsLayerItem* lights = userScene_->lights();
    const UserMap* user = doc_->userMap();
    if (!lights || !user)
        return;
    const auto i = lights->lightAt(p, kHoverPx / std::max(1e-9, userView_->pixelsPerMetre()));
    highlightUserLight(i && *i < user->lights.size() ? user->lights[*i].id : std::string());
}

void ViewLinker::onRobotHover(QPointF p) {
    const widgets::LightsLayerItem* lights = robotScene_->lights();
    const RobotMap* robot = doc_->robotMap();
    if (!lights || !robot || lights->lightCount() != robot->lights.size())
        return; // a live map being learned: nothing to link yet
    const auto i = lights->lightAt(p, kHoverPx / std::max(1e-9, robotView_->pixelsPerMetre()));
    if (!i || *i >= robot->lights.size())
        return showSelection();
    highlightRecords({robot->lights[*i].id});
}

ViewLinker::Highlight ViewLinker::userLightHighlight(const std::string& userLight) const {
    const UserMap* user = doc_->userMap();
    const UserLight* light = user && !userLight.empty() ? user->findLight(userLight) : nullptr;
    if (!light)
        return {};
    return {light->instances, {light->id}};
}

ViewLinker::Highlight ViewLinker::recordsHighlight(const std::vector<std::string>& records) const {
    const UserMap* user = doc_->userMap();
    Highlight h;
    for (const auto& r : records)
        if (const UserLight* l = user ? user->lightOfInstance(r) : nullptr) {
            h.lights.push_back(l->id);
            h.records.insert(h.records.end(), l->instances.begin(), l->instances.end());
        }
    if (h.lights.empty())
        h.records = records;
    return h;
}

void ViewLinker::highlightUserLight(const std::string& userLight) {
    const Highlight h = userLightHighlight(userLight);
    if (h.lights.empty())
        return showSelection();
    apply(h.records, h.lights);
}

void ViewLinker::highlightRecords(const std::vector<std::string>& records) {
    const Highlight h = recordsHighlight(records);
    if (h.records.empty())
        return showSelection();
    apply(h.records, h.lights);
}

void ViewLinker::select(Highlight h) {
    selection_ = std::move(h);
    showSelection();
}

void ViewLinker::highlightWaypoint(int row) {
    const Route* route = doc_->currentRoute();
    if (!route || row < 0 || static_cast<size_t>(row) >= route->waypoints.size())
        return select({});
    const Waypoint& w = route->waypoints[static_cast<size_t>(row)];
    if (w.instance)
        return select({{*w.instance}, {w.light}});
    select(userLightHighlight(w.light));
}

void ViewLinker::highlightMissionStep(int row) {
    const auto& mission = doc_->mission();
    if (!mission || row < 0 || static_cast<size_t>(row) >= mission->steps.size())
        return select({});
    const auto& step = mission->steps[static_cast<size_t>(row)];
    if (const auto* s = std::get_if<SegmentStep>(&step))
        return select(recordsHighlight(s->lights));
    const auto& j = std::get<JumpStep>(step);
    select(recordsHighlight({j.from_light, j.to_light}));
}

void ViewLinker::apply(const std::vector<std::string>& records,
                       const std::vector<std::string>& lights) {
    // Hover asks again on every mouse move: nothing to do while the cursor stays on a light.
    if (applied_ && records == records_ && lights == lights_)
        return;
    applied_ = true;
    records_ = records, lights_ = lights;
    localView_->setHighlightedLights(lights);
    if (widgets::LightsLayerItem* item = robotScene_->lights(); item && doc_->robotMap()) {
        std::vector<size_t> idx;
        const auto& all = doc_->robotMap()->lights;
        if (item->lightCount() == all.size())
            for (size_t i = 0; i < all.size(); ++i)
                if (std::find(records.begin(), records.end(), all[i].id) != records.end())
                    idx.push_back(i);
        if (idx != item->highlighted())
            item->setHighlighted(idx);
    }
    if (widgets::LightsLayerItem* item = userScene_->lights(); item && doc_->userMap()) {
        std::vector<size_t> idx;
        const auto& all = doc_->userMap()->lights;
        for (size_t i = 0; i < all.size() && i < item->lightCount(); ++i)
            if (std::find(lights.begin(), lights.end(), all[i].id) != lights.end())
                idx.push_back(i);
        if (idx != item->highlighted())
            item->setHighlighted(idx);
    }
}

} // namespace waymark::studio
