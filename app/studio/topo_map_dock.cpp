#include "topo_map_dock.hpp"

#include "project_document.hpp"
#include "topo_belief_bars.hpp"
#include "topo_map_view.hpp"

#include "base/json_file.hpp"
#include "topo/topo_map_io.hpp"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>

namespace waymark::studio {

namespace {
const TopoMap kNoMap;
} // namespace

TopoMapDock::TopoMapDock(ProjectDocument* doc, QWidget* parent)
    : QDockWidget(tr("Topological map"), parent), doc_(doc) {
    setObjectName(QStringLiteral("topoMapDock"));
    view_ = new widgets::TopoMapView;
    view_->setObjectName(QStringLiteral("topoMapView"));
    bars_ = new widgets::TopoBeliefBars;
    bars_->setObjectName(QStringLiteral("topoBeliefBars"));
    legend_ = new QLabel;
    legend_->setObjectName(QStringLiteral("topoMapLegend"));
    legend_->setWordWrap(true);
    legend_->setTextFormat(Qt::RichText);
    legend_->setContentsMargins(4, 2, 4, 2);

    auto* open = new QPushButton(tr("Open…"));
    auto* save = new QPushButton(tr("Save map…"));
    save->setObjectName(QStringLiteral("topoSaveButton"));
    save->setToolTip(tr("Write the map with its node names (waymark-topo-map JSON)"));
    send_ = new QPushButton(tr("Send the robot here"));
    send_->setObjectName(QStringLiteral("topoSendButton"));
    send_->setEnabled(false);
    send_->setToolTip(tr("Upload a topological mission to the place clicked on a branch"));
    auto* buttons = new QHBoxLayout;
    for (QPushButton* b : {open, save})
        buttons->addWidget(b);
    buttons->addStretch(1);
    buttons->addWidget(send_);

    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(legend_);
    layout->addWidget(view_, 1);
    auto* beliefTitle = new QLabel(tr("<b>Belief</b> (localisation, one bar per state)"));
    layout->addWidget(beliefTitle);
    layout->addWidget(bars_);
    layout->addLayout(buttons);
    setWidget(panel);

    openAction_ = new QAction(tr("Open &topological map…"), this);
    openAction_->setObjectName(QStringLiteral("openTopoMapAction"));
    openAction_->setToolTip(tr("Show a learned topological map (waymark-topo-map JSON)"));
    connect(openAction_, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open topological map"), QFileInfo(path_).absolutePath(),
            tr("Topological maps (*.json);;All files (*)"));
        if (!path.isEmpty())
            openTopoMap(path);
    });
    saveAction_ = new QAction(tr("&Topological map…"), this);
    saveAction_->setObjectName(QStringLiteral("saveTopoMapAction"));
    saveAction_->setToolTip(tr("Save the topological map with its node names"));
    connect(saveAction_, &QAction::triggered, this, [this] {
        if (!hasMap())
            return;
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Save topological map"), path_.isEmpty() ? mapId() + ".json" : path_,
            tr("Topological maps (*.json);;All files (*)"));
        if (!path.isEmpty())
            saveTopoMap(path);
    });
    connect(open, &QPushButton::clicked, openAction_, &QAction::trigger);
    connect(save, &QPushButton::clicked, saveAction_, &QAction::trigger);
    connect(doc_, &ProjectDocument::topoMapChanged, this, &TopoMapDock::onDocumentChanged);
    connect(send_, &QPushButton::clicked, this, [this] {
        if (destination_)
            emit destinationRequested(mapId(), QString::fromStdString(destination_->node),
                                      QString::fromStdString(destination_->toward),
                                      destination_->distance);
    });
    connect(view_, &widgets::TopoMapView::placeClicked, this, &TopoMapDock::onPlaceClicked);
    connect(view_, &widgets::TopoMapView::renameRequested, this, &TopoMapDock::onRenameRequested);
    connect(saveAction_, &QAction::changed, save,
            [this, save] { save->setEnabled(saveAction_->isEnabled()); });
    onDocumentChanged();
}

bool TopoMapDock::hasMap() const {
    return doc_->topoMap() != nullptr;
}

const TopoMap& TopoMapDock::topoMap() const {
    return doc_->topoMap() ? doc_->topoMap()->map : kNoMap;
}

QString TopoMapDock::mapId() const {
    return doc_->topoMap() ? QString::fromStdString(doc_->topoMap()->map_id) : QString();
}

QUndoStack* TopoMapDock::undoStack() const {
    return doc_->undoStack();
}

void TopoMapDock::onDocumentChanged() {
    const bool fresh = mapId() != shownId_; // another map, not a rename of the one shown
    shownId_ = mapId();
    if (fresh) {
        robot_.reset();
        bars_->setBeliefs({});
    }
    saveAction_->setEnabled(hasMap());
    refresh(fresh);
}

bool TopoMapDock::openTopoMap(const QString& path) {
    TopoMap loaded;
    std::string id;
    try {
        loaded = parseTopoMap(readOrderedJsonFile(path.toStdString()), path.toStdString(), id);
    } catch (const std::exception& e) {
        // InputError already reads "file: field: what is wrong"; nothing shown is touched.
        emit message(tr("Cannot open the topological map: %1").arg(QString::fromUtf8(e.what())),
                     true);
        return false;
    }
    path_ = path;
    showTopoMap(loaded, QString::fromStdString(id), QFileInfo(path).fileName());
    return true;
}

bool TopoMapDock::saveTopoMap(const QString& path) {
    if (!hasMap())
        return false;
    try {
        writeJsonFileAtomic(path.toStdString(), topoMapToJson(topoMap(), doc_->topoMap()->map_id));
    } catch (const std::exception& e) {
        emit message(tr("Cannot save the topological map: %1").arg(QString::fromUtf8(e.what())),
                     true);
        return false;
    }
    path_ = path;
    emit message(tr("Saved the topological map to %1").arg(QFileInfo(path).fileName()), false);
    return true;
}

void TopoMapDock::showTopoMap(const TopoMap& map, const QString& mapId, const QString& origin) {
    shownId_.clear(); // a map replaced by one of the same id is new too: fit it
    doc_->setTopoMap(map, mapId.toStdString(), origin.toStdString());
    const TopoMap& shown = topoMap();
    emit message(tr("Opened topological map %1: %2 nodes, %3 branches, %4 unexplored. Click a "
                    "branch to set a destination, double-click a node to name it.")
                     .arg(origin)
                     .arg(shown.nodes.size())
                     .arg(shown.branchCount() - shown.openStubs())
                     .arg(shown.openStubs()),
                 false);
    show();
    raise();
    // Once more after the dock settled in its tab.
    QTimer::singleShot(0, view_, [this] { view_->fitToContent(); });
}

bool TopoMapDock::renameNode(int node, const QString& name) {
    QString error;
    if (doc_->renameTopoNode(node, name, &error))
        return true;
    if (!error.isEmpty())
        emit message(error, true);
    return false;
}

void TopoMapDock::refresh(bool fit) {
    destination_.reset();
    send_->setEnabled(false);
    const TopoMap& map = topoMap();
    view_->setMap(map, fit);
    view_->setRobotState(robot_);
    updateTitle();
    if (!hasMap()) {
        legend_->setText(tr("No topological map. File → Open topological map… shows one learned "
                            "in the topo modality."));
        return;
    }
    legend_->setText(
        tr("%1 nodes, %2 branches, %3 unexplored stubs")
            .arg(map.nodes.size())
            .arg(map.branchCount() - map.openStubs())
            .arg(map.openStubs()) +
        QStringLiteral("<br><small>") +
        tr("Disc: a junction, one spoke per outlet; Yk: its corridor type arriving eastward "
           "(+x). Dashed “?”: unexplored. Arrow: the robot. Click a branch to set a destination; "
           "double-click a node to name it.") +
        QStringLiteral("</small>"));
}

void TopoMapDock::updateTitle() {
    if (!hasMap()) {
        setWindowTitle(tr("Topological map"));
        return;
    }
    const std::string& origin = doc_->topoMapOrigin();
    setWindowTitle(
        tr("Topological map — %1").arg(origin.empty() ? mapId() : QString::fromStdString(origin)));
}

void TopoMapDock::setRobotState(const std::optional<TopoState>& state) {
    robot_ = state;
    view_->setRobotState(state);
}

QString TopoMapDock::stateLabel(const TopoMap& map, const TopoState& s) {
    const TopoBranch& b = map.branches.at(size_t(s.branch));
    auto end = [&](int k) {
        const BranchEnd& e = b.ends[size_t(k)];
        return e.open() ? QStringLiteral("?") : QString::fromStdString(map.label(e.node));
    };
    return end(1 - s.toward) + QStringLiteral("→") + end(s.toward);
}

void TopoMapDock::setBeliefs(const std::vector<std::pair<TopoState, double>>& beliefs) {
    std::vector<std::pair<QString, double>> bars;
    for (const auto& [state, value] : beliefs)
        if (hasMap() && state.branch >= 0 && state.branch < int(topoMap().branches.size()))
            bars.emplace_back(stateLabel(topoMap(), state), value);
    bars_->setBeliefs(std::move(bars));
}

void TopoMapDock::onPlaceClicked(const QString& node, const QString& toward, double distance,
                                 QPointF scenePos) {
    if (!hasMap())
        return;
    const TopoMap& map = topoMap();
    const int a = map.findNode(node.toStdString()), z = map.findNode(toward.toStdString());
    if (a < 0 || z < 0)
        return;
    // The robot resolves places by the labels it knows, not by names given here since.
    const std::vector<std::string>& labels = doc_->topoMap()->robot_labels;
    destination_ = TopoPlace{labels.at(size_t(a)), labels.at(size_t(z)), distance};
    view_->setDestinationMark(scenePos);
    send_->setEnabled(true);
    emit message(tr("Destination: %1 m from %2 toward %3. “Send the robot here” uploads it.")
                     .arg(distance, 0, 'f', 1)
                     .arg(node, toward),
                 false);
}

void TopoMapDock::onRenameRequested(int node) {
    bool ok = false;
    const QString name = QInputDialog::getText(
        this, tr("Name node"),
        tr("Name of %1 (empty: %2):")
            .arg(QString::fromStdString(topoMap().label(node)))
            .arg(QStringLiteral("n%1").arg(node + 1)),
        QLineEdit::Normal, QString::fromStdString(topoMap().nodes.at(size_t(node)).name), &ok);
    if (ok)
        renameNode(node, name);
}

} // namespace waymark::studio
