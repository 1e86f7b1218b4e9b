#include "main_window.hpp"

#include "state_names.hpp"
#include "telemetry_views.hpp"

#include "code_placement_window.hpp"
#include "demo_session.hpp"
#include "document_views.hpp"
#include "help_texts.hpp"
#include "live_learning.hpp"
#include "marker_map_dock.hpp"
#include "print_codes_dialog.hpp"
#include "project_document.hpp"
#include "recent_files.hpp"
#include "robot_console.hpp"
#include "robot_link.hpp"
#include "robot_map_dock.hpp"
#include "robot_status_bar.hpp"
#include "robots_dock.hpp"
#include "route_dock.hpp"
#include "topo_map_dock.hpp"
#include "view_linker.hpp"

#include "local_view_widget.hpp"
#include "map_items.hpp"
#include "map_scenes.hpp"
#include "map_view.hpp"
#include "route_models.hpp"
#include "telemetry_plot.hpp"
#include "topo_map_view.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QItemSelectionModel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QSettings>
#include <QShowEvent>
#include <QStatusBar>
#include <QTableView>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>

#include <algorithm>
#include <cmath>

namespace waymark::studio {

using namespace waymark::protocol;

namespace {
// Bumped when the default dock layout changes, so that a saved older layout is not restored.
constexpr int kLayoutVersion = 3; // 3: the Robots dock
QString fileFilter() {
    return QObject::tr("Waymark projects (*.waymark);;All files (*)");
}
} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), doc_(new ProjectDocument(this)), link_(new RobotLink(this)),
      userScene_(new widgets::UserMapScene(this)) {
    setObjectName(QStringLiteral("MainWindow"));
    userView_ = new widgets::MapView;
    userView_->setObjectName(QStringLiteral("userMapView"));
    userView_->setScene(userScene_);
    userView_->setBackgroundBrush(QColor(250, 250, 246));
    setCentralWidget(userView_);

    buildDocks();
    buildActions();

    robotStatus_ = new RobotStatusBar(statusBar(), link_, this);

    views_ = new DocumentViews(doc_, userView_, userScene_, localView_, robotDock_->scene(), this);
    connect(doc_, &ProjectDocument::missionChanged, this, &MainWindow::showMissionSummary);
    connect(doc_, &ProjectDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(doc_, &ProjectDocument::filePathChanged, this, &MainWindow::updateTitle);

    connect(localView_, &widgets::LocalViewWidget::waypointRequested, doc_,
            [this](const Waypoint& w) { doc_->addWaypoint(w); });
    connect(localView_, &widgets::LocalViewWidget::observationMoveRequested, doc_,
            &ProjectDocument::setObservationPoint);
    connect(userScene_->frame(), &widgets::LocalViewFrameItem::moveRequested, doc_,
            &ProjectDocument::setObservationPoint);
    connect(userView_, &widgets::MapView::sceneClicked, doc_,
            [this](QPointF p) { doc_->setObservationPoint(p); });

    // The robot.
    connect(link_, &RobotLink::disconnected, this, [this](const QString& why) {
        log(QStringLiteral("info"), tr("Disconnected: %1").arg(why));
    });
    connect(link_, &RobotLink::connected, this, [this](const QString& server, bool sim) {
        log(QStringLiteral("info"), sim ? tr("Connected to %1 (simulation)").arg(server)
                                        : tr("Connected to %1").arg(server));
        link_->send(TelemetrySubscribe{5.0});
    });
    connect(link_, &RobotLink::requestFailed, this,
            [this](const QString& type, const QString& code, const QString& message) {
                showMessage(tr("%1 refused (%2): %3").arg(type, code, message), true);
            });
    connect(link_, &RobotLink::logReceived, this, &MainWindow::log);
    connect(link_, &RobotLink::missionEventReceived, this, [this](const MissionEvent& e) {
        const QString state = missionStateName(e.state);
        log(QStringLiteral("info"),
            e.reason.empty()
                ? tr("Mission %1: %2").arg(QString::fromStdString(e.id), state)
                : tr("Mission %1: %2 (%3)")
                      .arg(QString::fromStdString(e.id), state, QString::fromStdString(e.reason)));
    });
    connect(link_, &RobotLink::telemetryReceived, this, [this](const TelemetryEvent& e) {
        showTelemetry(e, {doc_, followRobot_->isChecked(), console_, robotDock_, markerDock_,
                          topoDock_, localView_, userScene_, plot_});
    });
    // Linked views: hovering a light in one map lights up the same light in the other; a
    // selected waypoint or mission step lights up its lights in both.
    linker_ = new ViewLinker(doc_, userView_, userScene_, robotDock_->view(), robotDock_->scene(),
                             localView_, this);
    connect(
        routeDock_->table()->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
        [this](const QModelIndex& i) { linker_->highlightWaypoint(i.isValid() ? i.row() : -1); });
    connect(robotDock_->stepsTable()->selectionModel(), &QItemSelectionModel::currentRowChanged,
            this, [this](const QModelIndex& i) {
                linker_->highlightMissionStep(i.isValid() ? i.row() : -1);
            });

    // The robot map grows in its view while the robot learns; the learned map replaces it.
    live_ = new LiveLearning(link_, this);
    connect(live_, &LiveLearning::changed, this, [this](bool newLight) {
        robotDock_->showLiveMap(live_->map(), newLight || live_->map().trajectory.size() % 25 == 1);
        robotDock_->setWindowTitle(
            tr("Robot map — learning: %1 light records").arg(live_->map().lights.size()));
    });
    connect(live_, &LiveLearning::finished, this, [this] {
        robotDock_->setWindowTitle(tr("Robot map"));
        // Back to the document's map: learning may have ended without a new lights map
        // (refused, abandoned, or a marker map); a learned one replaces it when it arrives.
        robotDock_->showDocumentMap();
        views_->refreshLocalViewOutline(); // it went with the scene's maps
    });
    connect(console_, &RobotConsole::message, this, [this](const QString& m) { showMessage(m); });
    connect(console_, &RobotConsole::error, this,
            [this](const QString& m) { showMessage(m, true); });
    connect(markerDock_, &MarkerMapDock::destinationRequested, console_,
            &RobotConsole::uploadMarkerMission);
    connect(console_, &RobotConsole::markerMapReceived, this, [this](const MarkerMap& map) {
        markerDock_->showMarkerMap(map, tr("from the robot"));
    });
    connect(topoDock_, &TopoMapDock::destinationRequested, console_,
            &RobotConsole::uploadTopoMission);
    connect(console_, &RobotConsole::topoMapReceived, this,
            [this](const TopoMap& map, const QString& mapId) {
                topoDock_->showTopoMap(map, mapId, tr("from the robot"));
            });

    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    // A layout saved by an older studio (another version number) is ignored: the default
    // layout, with the three views side by side, stays.
    layoutRestored_ =
        restoreState(settings.value(QStringLiteral("window/state")).toByteArray(), kLayoutVersion);
    views_->refreshAll();
    showMissionSummary();
    updateTitle();
}

MainWindow::~MainWindow() {
    delete demo_; // its robot first, while the views it reports to still exist
}

QTableView* MainWindow::routeTable() const {
    return routeDock_->table();
}

void MainWindow::buildDocks() {
    auto dock = [this](const QString& title, const QString& name, QWidget* w) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        return d;
    };

    // Robot map with the converted mission, its steps and the loop-pair tool.
    robotDock_ = new RobotMapDock(doc_, this);
    connect(robotDock_, &RobotMapDock::message, this, &MainWindow::showMessage);
    markerDock_ = new MarkerMapDock(doc_, this);
    connect(markerDock_, &MarkerMapDock::message, this, &MainWindow::showMessage);
    topoDock_ = new TopoMapDock(doc_, this);
    connect(topoDock_, &TopoMapDock::message, this, &MainWindow::showMessage);

    localView_ = new widgets::LocalViewWidget;
    localView_->setObjectName(QStringLiteral("localView"));
    localView_->setMinimumSize(300, 260);
    localDock_ = dock(tr("Local view"), QStringLiteral("localViewDock"), localView_);

    // Routes and the current route's waypoints.
    routeDock_ = new RouteDock(doc_, this);
    console_ = new RobotConsole(link_, doc_);
    console_->setObjectName(QStringLiteral("robotConsole"));
    // Scrolled: its many controls must not make the bottom row (and so the maps) tall.
    auto* consoleScroll = new QScrollArea;
    consoleScroll->setWidget(console_);
    consoleScroll->setWidgetResizable(true);
    consoleScroll->setFrameShape(QFrame::NoFrame);
    consoleDock_ = dock(tr("Robot console"), QStringLiteral("consoleDock"), consoleScroll);
    // The building's robots, each watched; the one chosen here is the console's.
    robots_ = new RobotsDock(doc_);
    robots_->setObjectName(QStringLiteral("robotsPanel"));
    robotsDock_ = dock(tr("Robots"), QStringLiteral("robotsDock"), robots_);
    connect(robots_, &RobotsDock::driveRequested, console_, &RobotConsole::connectTo);
    connect(robots_, &RobotsDock::posesChanged, this, [this](const std::vector<FleetPose>& poses) {
        std::vector<std::pair<QString, Pose2>> onUser, onRobot;
        for (const auto& p : poses) {
            onUser.emplace_back(p.name, p.user_map);
            onRobot.emplace_back(p.name, p.robot_map);
        }
        userScene_->setFleetPoses(onUser);
        robotDock_->scene()->setFleetPoses(onRobot);
    });

    plot_ = new widgets::TelemetryPlot;
    plotDock_ = dock(tr("Telemetry"), QStringLiteral("telemetryDock"), plot_);
    log_ = new QPlainTextEdit;
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(2000);
    logDock_ = dock(tr("Log"), QStringLiteral("logDock"), log_);
    resize(1500, 940);
    applyDefaultLayout();
}

void MainWindow::applyDefaultLayout() {
    // The product's promise: the distorted robot map (left) beside the corrected user map
    // (centre) and the local view over it (right), all three visible; tables and the robot
    // below them.
    QDockWidget* robotDock = robotDock_;
    QDockWidget* routeDock = routeDock_;
    const QList<QDockWidget*> docks{robotDock,    markerDock_, topoDock_, localDock_, routeDock,
                                    consoleDock_, robotsDock_, plotDock_, logDock_};
    for (QDockWidget* d : docks) {
        removeDockWidget(d);
        d->setFloating(false);
    }
    addDockWidget(Qt::LeftDockWidgetArea, robotDock);
    addDockWidget(Qt::LeftDockWidgetArea, markerDock_);
    tabifyDockWidget(robotDock, markerDock_);
    addDockWidget(Qt::LeftDockWidgetArea, topoDock_);
    tabifyDockWidget(markerDock_, topoDock_);
    addDockWidget(Qt::RightDockWidgetArea, localDock_);
    // Split first, tabify after: a dock already in a tab group does not split.
    addDockWidget(Qt::BottomDockWidgetArea, routeDock);
    splitDockWidget(routeDock, plotDock_, Qt::Horizontal);
    tabifyDockWidget(routeDock, consoleDock_);
    tabifyDockWidget(consoleDock_, robotsDock_);
    tabifyDockWidget(plotDock_, logDock_);
    for (QDockWidget* d : docks)
        d->show();
    robotDock->raise();
    routeDock->raise();
    plotDock_->raise();
    // The bottom row spans the width; the maps share what is above it.
    setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
    sizeDefaultLayout();
}

void MainWindow::sizeDefaultLayout() {
    // Dock sizes only take once the window has its size: called again from the first show.
    QDockWidget* robotDock = robotDock_;
    QDockWidget* routeDock = routeDock_;
    const int third = std::max(300, width() / 3);
    resizeDocks({robotDock, localDock_}, {third, third}, Qt::Horizontal);
    resizeDocks({routeDock}, {std::clamp(height() / 4, 180, 260)}, Qt::Vertical);
    resizeDocks({routeDock, plotDock_}, {width() / 2, width() / 2}, Qt::Horizontal);
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (!shown_ && !layoutRestored_)
        QTimer::singleShot(0, this, &MainWindow::sizeDefaultLayout); // after the first layout
    shown_ = true;
}

void MainWindow::buildActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newAct = file->addAction(tr("&New"), this, [this] {
        if (maybeSave())
            doc_->newProject();
    });
    newAct->setShortcut(QKeySequence::New);
    QAction* openAct = file->addAction(tr("&Open…"), this, [this] {
        if (!maybeSave())
            return;
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open project"), {}, fileFilter());
        if (!path.isEmpty())
            openProject(path);
    });
    openAct->setShortcut(QKeySequence::Open);
    recent_ = new RecentFiles(
        file->addMenu(tr("Open &Recent")),
        [this](const QString& path) {
            if (maybeSave())
                openProject(path);
        },
        this);
    file->addAction(markerDock_->openAction());
    file->addAction(topoDock_->openAction());
    QAction* saveAct = file->addAction(tr("&Save"), this, [this] { save(); });
    saveAct->setShortcut(QKeySequence::Save);
    QAction* saveAsAct = file->addAction(tr("Save &As…"), this, [this] { saveAs(); });
    saveAsAct->setShortcut(QKeySequence::SaveAs);
    QMenu* exportMenu = file->addMenu(tr("&Export"));
    exportMenu
        ->addAction(tr("&GeoJSON…"), this,
                    [this] {
                        QString path =
                            QFileDialog::getSaveFileName(this, tr("Export GeoJSON"), {},
                                                         tr("GeoJSON (*.geojson);;All files (*)"));
                        if (path.isEmpty())
                            return;
                        if (QFileInfo(path).suffix().isEmpty())
                            path += QStringLiteral(".geojson");
                        exportGeoJson(path);
                    })
        ->setObjectName(QStringLiteral("exportGeoJsonAction"));
    exportMenu->addAction(topoDock_->saveAction());
    file->addSeparator();
    file->addAction(tr("&Print codes…"), this, [this] { PrintCodesDialog(this).exec(); })
        ->setObjectName(QStringLiteral("printCodesAction"));
    file->addAction(tr("Plan code p&lacement…"), this, [this] { showCodePlacement(); })
        ->setObjectName(QStringLiteral("codePlacementAction"));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Fit maps"), this, &MainWindow::fitAllViews);
    view->addAction(tr("&Reset layout"), this,
                    [this] {
                        applyDefaultLayout();
                        QTimer::singleShot(0, this, &MainWindow::fitAllViews);
                    })
        ->setObjectName(QStringLiteral("resetLayoutAction"));
    followRobot_ = view->addAction(tr("Follow the &robot in the local view"));
    followRobot_->setObjectName(QStringLiteral("followRobotAction"));
    followRobot_->setCheckable(true);
    followRobot_->setChecked(true);
    followRobot_->setToolTip(
        tr("While a mission runs, the local view moves along before the robot leaves it"));
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>())
        view->addAction(d->toggleViewAction());

    QMenu* robot = menuBar()->addMenu(tr("&Robot"));
    QAction* estop = new QAction(tr("E-STOP"), this);
    estop->setShortcut(QKeySequence(Qt::Key_Escape));
    estop->setToolTip(tr("Emergency stop: the robot stops at once (Esc)"));
    connect(estop, &QAction::triggered, this, [this] {
        if (link_->send(Estop{}) < 0)
            showMessage(tr("E-STOP: not connected to a robot"), true);
        else
            log(QStringLiteral("warning"), tr("E-STOP sent"));
    });
    robot->addAction(estop);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* keys = help->addAction(tr("&Keyboard shortcuts"), this, [this] {
        QMessageBox box(QMessageBox::NoIcon, tr("Keyboard shortcuts"), shortcutsText(this),
                        QMessageBox::Close, this);
        box.exec();
    });
    keys->setShortcut(QKeySequence::HelpContents);
    help->addAction(tr("&About Waymark"), this,
                    [this] { QMessageBox::about(this, tr("About Waymark"), aboutText()); });

    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("mainToolBar"));
    bar->setMovable(false);
    bar->addAction(newAct);
    bar->addAction(openAct);
    bar->addAction(saveAct);
    bar->addSeparator();
    bar->addAction(undo);
    bar->addAction(redo);
    bar->addSeparator();
    bar->addAction(estop);
    if (QWidget* w = bar->widgetForAction(estop)) {
        w->setObjectName(QStringLiteral("estopButton"));
        w->setStyleSheet(
            QStringLiteral("QToolButton { background: #c62828; color: white; font-weight: bold; "
                           "padding: 4px 14px; "
                           "border-radius: 4px; } QToolButton:pressed { background: #8e0000; }"));
    }
}

bool MainWindow::openProject(const QString& path) {
    QString error;
    if (!doc_->open(path, &error)) {
        showMessage(error, true);
        return false;
    }
    recent_->add(path);
    showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()));
    userView_->fitToContent();
    robotDock_->view()->fitToContent();
    return true;
}

bool MainWindow::exportGeoJson(const QString& path) {
    QString error;
    if (!doc_->exportGeoJson(path, &error)) {
        showMessage(error, true);
        return false;
    }
    showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool MainWindow::saveProjectAs(const QString& path) {
    QString error;
    if (!doc_->save(path, &error)) {
        showMessage(error, true);
        return false;
    }
    recent_->add(path);
    showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool MainWindow::save() {
    if (doc_->filePath().isEmpty())
        return saveAs();
    return saveProjectAs(doc_->filePath());
}

bool MainWindow::saveAs() {
    QString path =
        QFileDialog::getSaveFileName(this, tr("Save project"), doc_->filePath(), fileFilter());
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".waymark");
    return saveProjectAs(path);
}

bool MainWindow::maybeSave() {
    if (!doc_->isModified())
        return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved changes"), tr("The project has unsaved changes. Save them?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveLayout();
    event->accept();
}

void MainWindow::saveLayout() {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState(kLayoutVersion));
}

void MainWindow::updateTitle() {
    const QString name =
        doc_->filePath().isEmpty() ? tr("untitled") : QFileInfo(doc_->filePath()).fileName();
    setWindowTitle(tr("%1[*] — Waymark").arg(name));
    setWindowModified(doc_->isModified());
}

CodePlacementWindow* MainWindow::showCodePlacement(const QString& world) {
    if (!placement_)
        placement_ = new CodePlacementWindow(this);
    placement_->setWindowFlag(Qt::Window);
    if (!world.isEmpty())
        placement_->openWorld(world);
    placement_->show();
    placement_->raise();
    return placement_;
}

void MainWindow::showMessage(const QString& text, bool error) {
    lastMessage_ = text;
    statusBar()->showMessage(text, error ? 0 : 8000);
    log(error ? QStringLiteral("error") : QStringLiteral("info"), text);
}

void MainWindow::log(const QString& level, const QString& text) {
    log_->appendPlainText(
        QStringLiteral("%1 [%2] %3")
            .arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")), level, text));
}

// --- Refresh from the document

void MainWindow::fitAllViews() {
    userView_->fitToContent();
    robotDock_->view()->fitToContent();
    markerDock_->view()->fitToContent();
    topoDock_->view()->fitToContent();
}

void MainWindow::showMissionSummary() {
    const auto& mission = doc_->mission();
    if (mission) {
        const auto [segments, nj] = mission->counts();
        statusBar()->showMessage(tr("Mission: %1 segments, %2 jumps, %3 m")
                                     .arg(segments)
                                     .arg(nj)
                                     .arg(mission->length(), 0, 'f', 1));
    } else if (doc_->robotMap()) {
        lastMessage_ = doc_->conversionError();
        statusBar()->showMessage(doc_->conversionError());
    }
}

// --- Demo

void MainWindow::startDemo(double speed, const QString& scenarioPath) {
    delete demo_;
    demo_ = new DemoSession(link_, this);
    const QString scenario =
        scenarioPath.isEmpty()
            ? DemoSession::resourceDir() + QStringLiteral("/scenarios/tsukuba.scenario.json")
            : scenarioPath;
    robotStatus_->beginLearning();
    connect(demo_, &DemoSession::progress, this, [this](int percent, const QString& text) {
        robotStatus_->setLearningProgress(percent);
        statusBar()->showMessage(text);
    });
    connect(demo_, &DemoSession::failed, this, [this](const QString& m) {
        robotStatus_->endLearning();
        showMessage(tr("Demo: %1").arg(m), true);
    });
    connect(demo_, &DemoSession::mapLearned, this, [this] {
        doc_->setLearnedMap(demo_->robotMap());
        console_->setEndpoint(QStringLiteral("127.0.0.1"), demo_->port());
        robotStatus_->endLearning();
        showMessage(tr("Demo: map learned (%1 light records, %2 lights after loop closing). "
                       "Click in the local view to add waypoints.")
                        .arg(doc_->robotMap()->lights.size())
                        .arg(doc_->userMap()->lights.size()));
    });
    connect(demo_, &DemoSession::topoMapLearned, this,
            [this](const TopoMap& map, const QString& mapId) {
                topoDock_->showTopoMap(map, mapId, tr("from the robot"));
                topoDock_->show();
                topoDock_->raise();
                console_->setEndpoint(QStringLiteral("127.0.0.1"), demo_->port());
                robotStatus_->endLearning();
                showMessage(tr("Demo: explored, %1 junctions. Click a branch in the topological "
                               "map to send the robot there.")
                                .arg(map.nodes.size()));
            });
    QString error;
    if (!demo_->start(scenario, speed, &error))
        showMessage(tr("Demo: %1").arg(error), true);
}

} // namespace waymark::studio
