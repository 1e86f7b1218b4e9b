#include "marker_map_dock.hpp"

#include "map_view.hpp"
#include "marker_map_scene.hpp"
#include "project_document.hpp"

#include "markers/marker_map_io.hpp"
#include "markers/marker_path.hpp"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QStringList>
#include <QTimer>
#include <QVBoxLayout>

namespace waymark::studio {

namespace {
// Within this distance of an observation point the robot counts as being on it (metres).
constexpr double kReachedM = 0.3;
} // namespace

MarkerMapDock::MarkerMapDock(ProjectDocument* doc, QWidget* parent)
    : QDockWidget(tr("Marker map"), parent), doc_(doc), scene_(new widgets::MarkerMapScene(this)) {
    setObjectName(QStringLiteral("markerMapDock"));
    view_ = new widgets::MapView;
    view_->setObjectName(QStringLiteral("markerMapView"));
    view_->setScene(scene_);
    view_->setBackgroundBrush(QColor(250, 250, 248));
    legend_ = new QLabel;
    legend_->setObjectName(QStringLiteral("markerMapLegend"));
    legend_->setWordWrap(true);
    legend_->setTextFormat(Qt::RichText);
    legend_->setContentsMargins(4, 2, 4, 2);
    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(legend_);
    layout->addWidget(view_, 1);
    send_ = new QPushButton(tr("Send the robot here"));
    send_->setEnabled(false);
    send_->setToolTip(tr("Upload a mission to the destination clicked on the marker map"));
    layout->addWidget(send_);
    connect(send_, &QPushButton::clicked, this, [this] {
        const MarkerMap* map = markerMap();
        if (!map || !destination_)
            return;
        missionMap_ = destination_->first;
        emit destinationRequested(map->global_maps[static_cast<size_t>(destination_->first)].id,
                                  destination_->second);
    });
    setWidget(panel);

    openAction_ = new QAction(tr("Open &marker map…"), this);
    openAction_->setObjectName(QStringLiteral("openMarkerMapAction"));
    openAction_->setToolTip(tr("Show a learned marker map (waymark-marker-map JSON)"));
    connect(openAction_, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open marker map"), QFileInfo(path_).absolutePath(),
            tr("Marker maps (*.json);;All files (*)"));
        if (!path.isEmpty())
            openMarkerMap(path);
    });
    connect(view_, &widgets::MapView::sceneClicked, this, &MarkerMapDock::onClicked);
    connect(doc_, &ProjectDocument::markerMapChanged, this, &MarkerMapDock::onMarkerMapChanged);
    onMarkerMapChanged();
}

const MarkerMap* MarkerMapDock::markerMap() const {
    return doc_->markerMap();
}

MarkerMapDock::~MarkerMapDock() = default;

bool MarkerMapDock::openMarkerMap(const QString& path) {
    MarkerMap loaded;
    try {
        loaded = loadMarkerMap(path.toStdString());
    } catch (const std::exception& e) {
        // InputError already reads "file: field: what is wrong"; nothing shown is touched.
        emit message(tr("Cannot open the marker map: %1").arg(QString::fromUtf8(e.what())), true);
        return false;
    }
    showMarkerMap(std::move(loaded), QFileInfo(path).fileName());
    path_ = path;
    return true;
}

void MarkerMapDock::showMarkerMap(MarkerMap map, const QString& origin) {
    path_.clear();
    doc_->setMarkerMap(map, origin.toStdString()); // redrawn by onMarkerMapChanged
    size_t points = 0, codes = 0;
    for (const auto& g : map.global_maps) {
        points += g.observation_points.size();
        codes += g.codes.size();
    }
    emit message(tr("Opened marker map %1: %2 global maps, %3 observation points, %4 codes. "
                    "Click on it to set a destination.")
                     .arg(origin)
                     .arg(map.global_maps.size())
                     .arg(points)
                     .arg(codes),
                 false);
}

void MarkerMapDock::onMarkerMapChanged() {
    const MarkerMap* map = markerMap();
    planned_.clear();
    destination_.reset();
    missionMap_.reset();
    send_->setEnabled(false);
    scene_->setMarkerMap(map);
    scene_->setRobotPose(robot_, robotMap_);
    setWindowTitle(map ? tr("Marker map — %1").arg(QString::fromStdString(doc_->markerMapOrigin()))
                       : tr("Marker map"));
    refreshLegend();
    if (!map)
        return;
    show();
    raise();
    view_->fitToContent();
    // Once more after the dock settled in its tab.
    QTimer::singleShot(0, view_, [this] { view_->fitToContent(); });
}

void MarkerMapDock::setLivePose(const Pose2& pose) {
    if (markerMap() && missionMap_)
        setRobotPose(pose, *missionMap_);
}

void MarkerMapDock::setRobotPose(const std::optional<Pose2>& pose, int mapIndex) {
    robot_ = pose;
    robotMap_ = mapIndex;
    scene_->setRobotPose(pose, mapIndex);
}

void MarkerMapDock::onClicked(QPointF scenePos) {
    const auto hit = scene_->sceneToMap(scenePos);
    if (!hit) {
        emit message(tr("Open a marker map first (File → Open marker map…)."), true);
        return;
    }
    setDestination(hit->first, hit->second);
}

bool MarkerMapDock::setDestination(int mapIndex, const Eigen::Vector2d& destination) {
    planned_.clear();
    destination_.reset();
    send_->setEnabled(false);
    const MarkerMap* markers = markerMap();
    if (!markers || mapIndex < 0 || mapIndex >= static_cast<int>(markers->global_maps.size()))
        return false;
    const GlobalMap& map = markers->global_maps[static_cast<size_t>(mapIndex)];
    const QString where = tr("Destination: %1, %2 (map %3)")
                              .arg(destination.x(), 0, 'f', 2)
                              .arg(destination.y(), 0, 'f', 2)
                              .arg(mapIndex + 1);
    std::vector<Eigen::Vector2d> drawn;
    const bool fromRobot = robot_ && robotMap_ == mapIndex;
    if (fromRobot) {
        if (const auto plan = planMarkerPath(map, *robot_, destination, kReachedM)) {
            planned_ = plan->path;
            drawn.push_back(robot_->t);
        }
    } else if (!map.observation_points.empty()) {
        // Without a pose the robot is taken to stand at the point the map was built from.
        const std::string first =
            map.joins.empty() ? map.observation_points.begin()->first : map.joins.front().from;
        if (const auto last = closestObservationPoint(map, destination))
            planned_ = shortestObservationPath(map, first, *last);
    }
    if (planned_.empty()) {
        scene_->setPlannedPath({destination}, mapIndex);
        emit message(
            tr("%1: no path, the observation points there are not linked to the start.").arg(where),
            true);
        return false;
    }
    QStringList names;
    for (const std::string& name : planned_) {
        drawn.push_back(map.observation_points.at(name).t);
        names << QString::fromStdString(name);
    }
    drawn.push_back(destination);
    destination_ = std::pair{mapIndex, destination};
    send_->setEnabled(true);
    scene_->setPlannedPath(drawn, mapIndex);
    const QString from = fromRobot ? tr("from the robot") : tr("from %1").arg(names.front());
    emit message(tr("%1, %2 via %3").arg(where, from, names.join(QStringLiteral(" → "))), false);
    return true;
}

void MarkerMapDock::refreshLegend() {
    const MarkerMap* map = markerMap();
    if (!map) {
        legend_->setText(tr("No marker map. File → Open marker map… shows one learned in the "
                            "markers modality."));
        return;
    }
    QStringList parts;
    for (size_t i = 0; i < map->global_maps.size(); ++i) {
        const GlobalMap& g = map->global_maps[i];
        const QColor c = widgets::MarkerMapScene::mapColor(static_cast<int>(i));
        parts << tr("<span style=\"color:%1\">■</span> map %2: %3 points, %4 codes")
                     .arg(c.name())
                     .arg(i + 1)
                     .arg(g.observation_points.size())
                     .arg(g.codes.size());
    }
    if (parts.isEmpty())
        parts << tr("The file holds no global map.");
    QString text = parts.join(QStringLiteral(" &nbsp; "));
    if (map->global_maps.size() > 1)
        text += QStringLiteral("<br>") +
                tr("Global maps are drawn side by side, %1 m apart: their frames are unrelated.")
                    .arg(widgets::MarkerMapScene::kGap);
    text += QStringLiteral("<br><small>") +
            tr("Arrow: a code, pointing where its face looks. Ring: an observation point. "
               "Dashed: points that see a common code. Click to set a destination.") +
            QStringLiteral("</small>");
    legend_->setText(text);
}

} // namespace waymark::studio
