#include "robot_map_dock.hpp"

#include "project_document.hpp"

#include "map_scenes.hpp"
#include "map_view.hpp"
#include "route_models.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>

namespace waymark::studio {

RobotMapDock::RobotMapDock(ProjectDocument* doc, QWidget* parent)
    : QDockWidget(tr("Robot map"), parent), doc_(doc), scene_(new widgets::RobotMapScene(this)) {
    setObjectName(QStringLiteral("robotMapDock"));
    view_ = new widgets::MapView;
    view_->setObjectName(QStringLiteral("robotMapView"));
    view_->setScene(scene_);
    view_->setBackgroundBrush(QColor(246, 246, 250));
    stepsModel_ = new widgets::MissionStepsModel(this);
    steps_ = new QTableView;
    steps_->setModel(stepsModel_);
    steps_->verticalHeader()->hide();
    steps_->horizontalHeader()->setStretchLastSection(true);
    pick_ = new QPushButton(tr("Pick loop pair…"));
    pick_->setToolTip(tr("Click two records of one physical light in the robot map"));
    pairs_ = new QListWidget;
    pairs_->setMaximumHeight(52);
    remove_ = new QPushButton(tr("Remove pair"));
    connect(pick_, &QPushButton::clicked, this, &RobotMapDock::startPickingPair);
    connect(remove_, &QPushButton::clicked, this,
            [this] { doc_->removeLoopPair(pairs_->currentRow()); });

    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(view_);
    split->addWidget(steps_);
    split->setStretchFactor(0, 4);
    split->setStretchFactor(1, 1);
    split->setSizes({480, 110}); // the map first: the steps table is a glance
    steps_->setMinimumHeight(60);
    layout->addWidget(split, 1);
    health_ = new QLabel;
    health_->setObjectName(QStringLiteral("routeHealthLabel"));
    health_->setWordWrap(true);
    health_->setVisible(false);
    layout->addWidget(health_);
    auto* pairRow = new QHBoxLayout;
    pairRow->addWidget(pick_);
    pairRow->addWidget(remove_);
    layout->addLayout(pairRow);
    layout->addWidget(pairs_);
    setWidget(panel);

    connect(view_, &widgets::MapView::sceneClicked, this, &RobotMapDock::onClicked);
    connect(doc_, &ProjectDocument::mapsChanged, this, &RobotMapDock::refreshMaps);
    connect(doc_, &ProjectDocument::missionChanged, this, &RobotMapDock::refreshMission);
    refreshMaps();
    refreshMission();
}

void RobotMapDock::refreshMaps() {
    scene_->setMaps(doc_->robotMap(), doc_->userMap());
    // A new map is fitted; the same map redrawn (a loop pair, undo) keeps the user's zoom.
    const std::string id = doc_->robotMap() ? doc_->robotMap()->map_id : std::string();
    const bool fresh = id != fittedMapId_;
    fittedMapId_ = id;
    if (fresh)
        view_->fitToContent();
    else
        view_->refitUnlessZoomed();
    // Once more after the layout settled (docks may still be resizing).
    QTimer::singleShot(0, view_, [this] { view_->refitUnlessZoomed(); });
    pairs_->clear();
    for (const auto& p : doc_->state().loop_pairs)
        pairs_->addItem(QStringLiteral("%1 ↔ %2").arg(QString::fromStdString(p.first),
                                                      QString::fromStdString(p.second)));
}

void RobotMapDock::showDocumentMap() {
    fittedMapId_.clear(); // the live map was shown: fit the document's again
    refreshMaps();
    refreshMission();
}

void RobotMapDock::showLiveMap(const RobotMap& live, bool fit) {
    scene_->setMaps(&live, nullptr);
    if (fit)
        view_->fitToContent();
}

void RobotMapDock::refreshMission() {
    const auto& mission = doc_->mission();
    const auto& health = doc_->routeHealth();
    scene_->setMission(mission ? &*mission : nullptr, health ? &*health : nullptr);
    stepsModel_->setMission(mission ? &*mission : nullptr);
    // Route health, before any upload: where the robot would drive too long without a light.
    health_->setVisible(health.has_value());
    if (!health)
        return;
    if (health->warnings() == 0) {
        health_->setText(tr("Route health: at most %1 m without a mapped light (limit %2 m)")
                             .arg(health->max_gap, 0, 'f', 1)
                             .arg(health->gap_limit, 0, 'f', 0));
        health_->setStyleSheet(QString());
        return;
    }
    QStringList lines;
    for (const SegmentHealth& h : health->segments)
        if (h.warning)
            lines << tr("⚠ segment %1 (step %2): %3 m without a mapped light (limit %4 m), %5 "
                        "lights passed")
                         .arg(h.segment + 1)
                         .arg(h.step + 1)
                         .arg(h.longest_gap, 0, 'f', 1)
                         .arg(health->gap_limit, 0, 'f', 0)
                         .arg(h.lights_passed);
    health_->setText(lines.join(QLatin1Char('\n')));
    health_->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
}

void RobotMapDock::startPickingPair() {
    picking_ = true;
    first_.clear();
    emit message(tr("Click the first record of the light in the robot map."), false);
}

void RobotMapDock::onClicked(QPointF point) {
    if (!picking_)
        return;
    const QString id = QString::fromStdString(doc_->nearestRecord(point));
    if (id.isEmpty()) {
        emit message(tr("No light record there; click closer to a light."), false);
        return;
    }
    if (first_.isEmpty()) {
        first_ = id;
        emit message(tr("First record %1; now click the other record of the same light.").arg(id),
                     false);
        return;
    }
    picking_ = false;
    QString error;
    if (doc_->addLoopPair({first_.toStdString(), id.toStdString()}, &error))
        emit message(tr("Loop %1–%2 closed; user map recomputed.").arg(first_, id), false);
    else
        emit message(tr("Cannot close the loop %1–%2: %3").arg(first_, id, error), true);
    first_.clear();
}

} // namespace waymark::studio
