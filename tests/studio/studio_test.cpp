// The studio: an offscreen smoke test of the main window on a sample project (settings in a
// temporary directory), local-view clicks, undo/redo, route-table edits, the project file.
#include "test_support.hpp"

#include "help_texts.hpp"
#include "lights_layer_item.hpp"
#include "local_view_widget.hpp"
#include "main_window.hpp"
#include "map_items.hpp"
#include "map_scenes.hpp"
#include "map_view.hpp"
#include "project_document.hpp"
#include "project_file.hpp"
#include "robot_link.hpp"
#include "robot_map_dock.hpp"
#include "route_models.hpp"

#include "lights/robot_map.hpp"
#include "markers/code_detector.hpp"
#include "protocol/messages.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>

#include <QAction>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>

using namespace waymark;
using namespace waymark::studio;

class StudioTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void projectFileRoundTrip();
    void goldenProjectRoundTrips();
    void corruptProjectLeavesTheDocumentUnchanged();
    void documentEditsUndoAndRedo();
    void loopPairsRecomputeTheUserMap();
    void aRedrawnMapKeepsTheUsersZoom();
    void loopPairToolOfTheRobotMapView();
    void mainWindowSmoke();
    void threeViewsSideBySideAndResetLayout();
    void theLayoutIsRestoredAtTheNextStart();
    void helpAboutShortcutsExportAndNoIdleProgress();
    void routeHealthWarnsOfATooLongSegment();
    void hoverAndSelectionLinkTheViews();
    void theLiveRobotIsInEveryViewWithItsActiveStep();
    void clickInLocalViewAddsAnchoredWaypoint();
    void routeTableEditsOffsets();

  private:
    QString writeSampleProject(const QString& name);
    QTemporaryDir dir_;
};

void StudioTest::initTestCase() {
    test_support::isolateSettings();
    QVERIFY(dir_.isValid());
}

QString StudioTest::writeSampleProject(const QString& name) {
    ProjectDocument doc;
    doc.setLearnedMap(test_support::sampleMap().robot());
    const QString path = dir_.filePath(name);
    QString error;
    if (!doc.save(path, &error))
        qWarning() << error;
    return path;
}

void StudioTest::projectFileRoundTrip() {
    ProjectDocument doc;
    doc.setLearnedMap(test_support::sampleMap().robot());
    QVERIFY(doc.userMap());
    const auto& user = *doc.userMap();
    doc.addWaypoint(Waypoint{user.lights[0].id, user.lights[0].instances[0], {0.5, 0.25}});
    doc.addWaypoint(Waypoint{user.lights[3].id, std::nullopt, {}});
    doc.renameRoute(QStringLiteral("Été → 東"));
    doc.setObservationPoint(QPointF(3, -4));
    QVERIFY(doc.isModified());
    const QString path = dir_.filePath(QStringLiteral("round.waymark"));
    QString error;
    QVERIFY2(doc.save(path, &error), qPrintable(error));
    QVERIFY(!doc.isModified());

    ProjectDocument other;
    QVERIFY2(other.open(path, &error), qPrintable(error));
    QVERIFY(!other.isModified());
    QCOMPARE(other.robotMap()->map_id, doc.robotMap()->map_id);
    QCOMPARE(other.routes().size(), size_t(1));
    QCOMPARE(other.currentRoute()->name, std::string("Été → 東"));
    QCOMPARE(other.currentRoute()->waypoints[0].offset.x(), 0.5);
    QCOMPARE(*other.currentRoute()->waypoints[0].instance, user.lights[0].instances[0]);
    QVERIFY(!other.currentRoute()->waypoints[1].instance);
    QCOMPARE(other.view().centre.y(), -4.0);
    // Saving what was read writes the same text.
    ProjectData a, b;
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const std::string text = f.readAll().toStdString();
    a = parseProject(text, "round.waymark");
    QCOMPARE(projectToJsonText(a), text);
}

// tests/data/golden/project.waymark (the golden robot map, one route with an anchored and a
// plain waypoint) opens and saves back byte for byte; WAYMARK_UPDATE_GOLDEN=1 rewrites it.
void StudioTest::goldenProjectRoundTrips() {
    const QString golden =
        QStringLiteral(WAYMARK_SOURCE_DIR) + QStringLiteral("/tests/data/golden/project.waymark");
    QString error;
    if (qEnvironmentVariable("WAYMARK_UPDATE_GOLDEN") == QStringLiteral("1")) {
        ProjectDocument doc;
        doc.setLearnedMap(
            loadRobotMap(std::string(WAYMARK_SOURCE_DIR) + "/tests/data/golden/robot-map.json"));
        const auto& user = *doc.userMap();
        doc.addWaypoint(Waypoint{user.lights[0].id, user.lights[0].instances[0], {0.5, 0.25}});
        doc.addWaypoint(Waypoint{user.lights[2].id, std::nullopt, {}});
        doc.renameRoute(QStringLiteral("golden"));
        QVERIFY2(doc.save(golden, &error), qPrintable(error));
        return;
    }
    ProjectDocument doc;
    QVERIFY2(doc.open(golden, &error), qPrintable(error));
    const QString again = dir_.filePath(QStringLiteral("golden-again.waymark"));
    QVERIFY2(doc.save(again, &error), qPrintable(error));
    QFile a(golden), b(again);
    QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    QVERIFY2(a.readAll() == b.readAll(),
             "project.waymark no longer round-trips byte for byte: if the format changed on "
             "purpose, rerun with WAYMARK_UPDATE_GOLDEN=1 and review the diff");
}

void StudioTest::corruptProjectLeavesTheDocumentUnchanged() {
    const QString good = writeSampleProject(QStringLiteral("good.waymark"));
    ProjectDocument doc;
    QString error;
    QVERIFY(doc.open(good, &error));
    doc.addWaypoint(Waypoint{doc.userMap()->lights[1].id, std::nullopt, {}});
    const std::string before = doc.robotMap()->map_id;

    QFile in(good);
    QVERIFY(in.open(QIODevice::ReadOnly));
    QByteArray text = in.readAll();
    struct Case {
        const char* name;
        QByteArray content;
        const char* expected;
    };
    QByteArray badField = text;
    const int at = badField.indexOf("\"x\":", badField.indexOf("\"lights\""));
    QVERIFY(at > 0);
    badField.insert(at + 4, " \"oops\", \"ignored\":");
    const std::vector<Case> cases = {
        {"syntax.waymark", text.left(text.size() / 2), "syntax error"},
        {"field.waymark", badField, "/robot_map/lights/0"},
        {"format.waymark", QByteArray(R"({"format": "waymark-route", "version": 1})"), "/format"},
        {"version.waymark", QByteArray(R"({"format": "waymark-project", "version": 9})"),
         "/version"},
    };
    for (const auto& c : cases) {
        const QString path = dir_.filePath(QString::fromLatin1(c.name));
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(c.content);
        out.close();
        QSignalSpy maps(&doc, &ProjectDocument::mapsChanged);
        QVERIFY(!doc.open(path, &error));
        QVERIFY2(error.contains(QString::fromLatin1(c.name)) &&
                     error.contains(QString::fromLatin1(c.expected)),
                 qPrintable(error));
        QCOMPARE(maps.count(), 0);
        QCOMPARE(doc.filePath(), good);
        QCOMPARE(doc.robotMap()->map_id, before);
        QCOMPARE(doc.currentRoute()->waypoints.size(), size_t(1));
        QVERIFY(doc.isModified());
    }
}

void StudioTest::documentEditsUndoAndRedo() {
    ProjectDocument doc;
    doc.setLearnedMap(test_support::sampleMap().robot());
    QUndoStack* undo = doc.undoStack();
    const auto& lights = doc.userMap()->lights;
    for (int i = 0; i < 3; ++i)
        doc.addWaypoint(Waypoint{lights[static_cast<size_t>(i)].id, std::nullopt, {}});
    QCOMPARE(doc.currentRoute()->waypoints.size(), size_t(3));
    // Three user lights of one corridor: a mission, not merely "a mission or an error".
    QVERIFY2(doc.mission().has_value(), qPrintable(doc.conversionError()));

    doc.moveWaypoint(0, 2);
    QCOMPARE(doc.currentRoute()->waypoints[2].light, lights[0].id);
    doc.setWaypointOffset(1, {1.0, 0.0});
    doc.setWaypointOffset(1, {1.5, 0.0}); // merges with the previous edit
    doc.deleteWaypoint(0);
    doc.renameRoute(QStringLiteral("renamed"));
    QCOMPARE(doc.currentRoute()->waypoints.size(), size_t(2));
    QCOMPARE(doc.currentRoute()->waypoints[0].offset.x(), 1.5);

    undo->undo(); // rename
    QCOMPARE(doc.currentRoute()->name, std::string("Route 1"));
    undo->undo(); // delete
    QCOMPARE(doc.currentRoute()->waypoints.size(), size_t(3));
    undo->undo(); // both offset edits at once
    QCOMPARE(doc.currentRoute()->waypoints[1].offset.x(), 0.0);
    undo->undo(); // reorder
    QCOMPARE(doc.currentRoute()->waypoints[0].light, lights[0].id);
    undo->redo();
    undo->redo();
    QCOMPARE(doc.currentRoute()->waypoints[1].offset.x(), 1.5);
    // Invalid requests push nothing.
    const int count = undo->count();
    doc.deleteWaypoint(7);
    doc.moveWaypoint(0, 9);
    doc.addWaypoint(Waypoint{"no-such-light", std::nullopt, {}});
    QCOMPARE(undo->count(), count);
}

namespace {
// Returns `robot` without its crossing labels: its blocks stay open until a pair is picked.
RobotMap withoutCrossings(RobotMap robot) {
    for (auto& l : robot.lights)
        l.crossing.reset();
    robot.map_id = computeMapId(robot); // another map: the labels are part of its content
    return robot;
}
} // namespace

// Zooms `view` in by two wheel notches at its centre, as a user does.
static void zoomIn(QGraphicsView* view) {
    const QPointF at = view->viewport()->rect().center();
    QWheelEvent e(at, view->viewport()->mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton,
                  Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view->viewport(), &e);
}

void StudioTest::aRedrawnMapKeepsTheUsersZoom() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const auto& sample = test_support::sampleMap();
    ProjectDocument& doc = *window.document();
    doc.setLearnedMap(withoutCrossings(sample.robot()));
    QTest::qWait(0);
    widgets::MapView* user = window.userMapView();
    widgets::MapView* robot = window.robotMapDock()->view();
    const double fittedUser = user->pixelsPerMetre(), fittedRobot = robot->pixelsPerMetre();
    zoomIn(user);
    zoomIn(robot);
    const double zoomedUser = user->pixelsPerMetre(), zoomedRobot = robot->pixelsPerMetre();
    QVERIFY(zoomedUser > 1.2 * fittedUser);
    QVERIFY(zoomedRobot > 1.2 * fittedRobot);
    // A loop pair redraws both maps (a new user map): the user's zoom stays, also after undo.
    const auto records = sample.records("N:C");
    QString error;
    QVERIFY2(doc.addLoopPair({records[0], records[1]}, &error), qPrintable(error));
    QTest::qWait(0);
    QCOMPARE(user->pixelsPerMetre(), zoomedUser);
    QCOMPARE(robot->pixelsPerMetre(), zoomedRobot);
    doc.undoStack()->undo();
    QTest::qWait(0);
    QCOMPARE(user->pixelsPerMetre(), zoomedUser);
    QCOMPARE(robot->pixelsPerMetre(), zoomedRobot);
    // Another map is fitted again.
    doc.setLearnedMap(sample.robot());
    QTest::qWait(0);
    QVERIFY(user->pixelsPerMetre() < zoomedUser);
    QVERIFY(robot->pixelsPerMetre() < zoomedRobot);
}

void StudioTest::loopPairsRecomputeTheUserMap() {
    // The sample without its crossing labels: the block stays open until a pair is picked.
    const auto& sample = test_support::sampleMap();
    ProjectDocument doc;
    doc.setLearnedMap(withoutCrossings(sample.robot()));
    const auto* userBefore = doc.userMap();
    const size_t lightsBefore = userBefore->lights.size();
    QString error;
    QVERIFY(!doc.addLoopPair({"l1", "l1"}, &error));
    QVERIFY(!doc.addLoopPair({"l1", "nope"}, &error));
    QVERIFY(!error.isEmpty());
    QCOMPARE(doc.userMap(), userBefore);
    const auto records = sample.records("N:C");
    QVERIFY(records.size() >= 2);
    QSignalSpy maps(&doc, &ProjectDocument::mapsChanged);
    QVERIFY2(doc.addLoopPair({records[0], records[1]}, &error), qPrintable(error));
    QCOMPARE(maps.count(), 1);
    QCOMPARE(doc.state().loop_pairs.size(), size_t(1));
    QVERIFY(doc.userMap()->lights.size() < lightsBefore);
    QVERIFY(doc.userMap()->lightOfInstance(records[0]) ==
            doc.userMap()->lightOfInstance(records[1]));
    doc.undoStack()->undo();
    QCOMPARE(doc.state().loop_pairs.size(), size_t(0));
    QCOMPARE(doc.userMap(), userBefore);
    doc.undoStack()->redo();
    QCOMPARE(doc.state().loop_pairs.size(), size_t(1));
    doc.removeLoopPair(0);
    QCOMPARE(doc.userMap()->lights.size(), lightsBefore);
}

// The loop-pair tool belongs to the robot map's dock: "Pick loop pair…", then a click on each
// record of the light, closes the loop through the document (undoable); "Remove pair" opens it.
void StudioTest::loopPairToolOfTheRobotMapView() {
    const auto& sample = test_support::sampleMap();
    ProjectDocument doc;
    doc.setLearnedMap(withoutCrossings(sample.robot()));
    RobotMapDock dock(&doc);
    dock.resize(800, 700);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    dock.view()->fitToContent();
    QSignalSpy messages(&dock, &RobotMapDock::message);
    const auto records = sample.records("N:C");
    QVERIFY(records.size() >= 2);
    auto click = [&](const std::string& id) {
        const Pose2& at = doc.robotMap()->findLight(id)->pose;
        const QPoint px = dock.view()->mapFromScene(QPointF(at.x(), at.y()));
        QTest::mouseClick(dock.view()->viewport(), Qt::LeftButton, {}, px);
    };
    click(records[0]); // not picking: a click does nothing
    QCOMPARE(messages.count(), 0);
    QTest::mouseClick(dock.pickPairButton(), Qt::LeftButton);
    QVERIFY(dock.pickingPair());
    click(records[0]);
    QVERIFY2(messages.last().at(0).toString().contains(QString::fromStdString(records[0])),
             qPrintable(messages.last().at(0).toString()));
    click(records[1]);
    QVERIFY(!dock.pickingPair());
    QVERIFY2(messages.last().at(0).toString().contains(QStringLiteral("closed")),
             qPrintable(messages.last().at(0).toString()));
    QCOMPARE(doc.state().loop_pairs.size(), size_t(1));
    QCOMPARE(doc.state().loop_pairs[0].first, records[0]);
    QCOMPARE(doc.state().loop_pairs[0].second, records[1]);
    QCOMPARE(dock.pairList()->count(), 1);
    dock.pairList()->setCurrentRow(0);
    QTest::mouseClick(dock.removePairButton(), Qt::LeftButton);
    QCOMPARE(doc.state().loop_pairs.size(), size_t(0));
    QCOMPARE(dock.pairList()->count(), 0);
    doc.undoStack()->undo();
    QCOMPARE(dock.pairList()->count(), 1);
}

void StudioTest::mainWindowSmoke() {
    const QString path = writeSampleProject(QStringLiteral("smoke.waymark"));
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openProject(path));
    QVERIFY(window.document()->userMap());
    QVERIFY(!window.document()->localView().lights.empty());
    QVERIFY(!window.document()->isModified());
    QVERIFY(window.findChild<QWidget*>(QStringLiteral("estopButton")));
    QVERIFY(window.findChild<QWidget*>(QStringLiteral("estopButton"))->isVisible());
    QVERIFY(!window.openProject(dir_.filePath(QStringLiteral("missing.waymark"))));
    QVERIFY(window.lastMessage().contains(QStringLiteral("missing.waymark")));
    QVERIFY(window.document()->userMap());
    // The recent-files list went to the temporary settings.
    QVERIFY(QSettings()
                .value(QStringLiteral("recentFiles"))
                .toStringList()
                .contains(QFileInfo(path).absoluteFilePath()));
}

void StudioTest::threeViewsSideBySideAndResetLayout() {
    // The robot map, the user map and the local view are all visible at once, left to right,
    // not on top of one another; View → Reset layout brings a closed one back there.
    const QString path = writeSampleProject(QStringLiteral("layout.waymark"));
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openProject(path));
    QWidget* robot = window.robotMapDock()->view();
    QWidget* user = window.userMapView();
    QWidget* local = window.localView();
    auto rect = [&](QWidget* w) { return QRect(w->mapTo(&window, QPoint(0, 0)), w->size()); };
    auto checkSideBySide = [&] {
        QTest::qWait(0); // the default sizes apply after the first layout
        for (QWidget* w : {robot, user, local}) {
            QVERIFY2(w->isVisible(), qPrintable(w->objectName()));
            QVERIFY2(w->width() > 200 && w->height() > 200,
                     qPrintable(QStringLiteral("%1 %2x%3 in %4x%5")
                                    .arg(w->objectName())
                                    .arg(w->width())
                                    .arg(w->height())
                                    .arg(window.width())
                                    .arg(window.height())));
        }
        QVERIFY(rect(robot).right() < rect(user).left());
        QVERIFY(rect(user).right() < rect(local).left());
        QVERIFY(!rect(robot).intersects(rect(user)) && !rect(user).intersects(rect(local)));
    };
    checkSideBySide();
    window.robotMapDock()->close();
    QVERIFY(!robot->isVisible());
    auto* reset = window.findChild<QAction*>(QStringLiteral("resetLayoutAction"));
    QVERIFY(reset);
    reset->trigger();
    QTRY_VERIFY(robot->isVisible());
    checkSideBySide();
}

void StudioTest::theLayoutIsRestoredAtTheNextStart() {
    {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* telemetry = window.findChild<QDockWidget*>(QStringLiteral("telemetryDock"));
        QVERIFY(telemetry && telemetry->isVisible());
        telemetry->hide(); // the user closed it
        window.saveLayout();
    }
    {
        MainWindow next;
        next.show();
        QVERIFY(QTest::qWaitForWindowExposed(&next));
        auto* telemetry = next.findChild<QDockWidget*>(QStringLiteral("telemetryDock"));
        QVERIFY(telemetry);
        QVERIFY(!telemetry->isVisible()); // restored as it was left
        QVERIFY(next.robotMapDock()->isVisible());
    }
    QSettings().remove(QStringLiteral("window")); // the other cases start from the default
}

void StudioTest::helpAboutShortcutsExportAndNoIdleProgress() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    // No mission: no mission progress.
    auto* progress = window.findChild<QProgressBar*>(QStringLiteral("progressBar"));
    QVERIFY(progress);
    QVERIFY(!progress->isVisible());
    // Export needs a map; with none, a precise error and no file.
    const QString out = dir_.filePath(QStringLiteral("map.geojson"));
    QVERIFY(!window.exportGeoJson(out));
    QCOMPARE(window.lastMessage(), QStringLiteral("Nothing to export: learn or open a map first"));
    QVERIFY(!QFile::exists(out));
    QVERIFY(window.openProject(writeSampleProject(QStringLiteral("export.waymark"))));
    QVERIFY(window.exportGeoJson(out));
    QFile f(out);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const auto geo = nlohmann::json::parse(f.readAll().toStdString());
    QCOMPARE(geo.at("type").get<std::string>(), std::string("FeatureCollection"));
    size_t points = 0;
    for (const auto& feature : geo.at("features"))
        points += feature.at("geometry").at("type") == "Point";
    QCOMPARE(points, window.document()->userMap()->lights.size());
    QVERIFY(!progress->isVisible());
    // Telemetry of a robot with no mission (where "Mission 0%" used to show): still no bar;
    // with a mission it shows its progress.
    protocol::TelemetryEvent idle;
    idle.state = protocol::RobotState::Idle;
    emit window.link()->telemetryReceived(idle);
    QVERIFY(!progress->isVisible());
    idle.state = protocol::RobotState::Navigating;
    idle.mission = protocol::MissionProgress{"m1", 0, 0.25};
    emit window.link()->telemetryReceived(idle);
    QVERIFY(progress->isVisible());
    QCOMPARE(progress->value(), 25);
    idle.mission.reset();
    idle.state = protocol::RobotState::Idle;
    emit window.link()->telemetryReceived(idle);
    QVERIFY(!progress->isVisible());
    // Help: the versions of the libraries, and the shortcuts of the menus.
    const QString about = aboutText();
    QVERIFY(about.contains(QString::fromLatin1(qVersion())));
    QVERIFY(about.contains(QString::fromStdString(cv::getVersionString())));
    QVERIFY(about.contains(QString::fromStdString(dmtxLibraryVersion())));
    QVERIFY(about.contains(QStringLiteral("QCustomPlot")));
    QVERIFY(!dmtxLibraryVersion().empty());
    const QString keys = shortcutsText(&window);
    for (const QKeySequence& k : {QKeySequence(QKeySequence::Save), QKeySequence(Qt::Key_Escape),
                                  QKeySequence(QKeySequence::Undo)})
        QVERIFY2(keys.contains(k.toString(QKeySequence::NativeText).toHtmlEscaped()),
                 qPrintable(keys));
    QVERIFY(keys.contains(QStringLiteral("E-STOP")));
    QVERIFY(window.findChild<QAction*>(QStringLiteral("exportGeoJsonAction")));
}

void StudioTest::routeHealthWarnsOfATooLongSegment() {
    // A route between two neighbouring lights is healthy; its end moved 25 m off the last light
    // (an offset, as typed in the route table) leaves a stretch longer than the paper's 10 m
    // without a mapped light: listed under the robot map and drawn in it, before any upload.
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openProject(writeSampleProject(QStringLiteral("health.waymark"))));
    ProjectDocument& doc = *window.document();
    const auto& user = *doc.userMap();
    doc.addWaypoint(Waypoint{user.lights[0].id, user.lights[0].instances[0], {}});
    doc.addWaypoint(Waypoint{user.lights[1].id, user.lights[1].instances[0], {}});
    QVERIFY2(doc.mission().has_value(), qPrintable(doc.conversionError()));
    auto* label = window.robotMapDock()->findChild<QLabel*>(QStringLiteral("routeHealthLabel"));
    QVERIFY(label);
    QVERIFY(label->isVisible());
    QVERIFY2(label->text().startsWith(QStringLiteral("Route health: at most")),
             qPrintable(label->text()));
    QCOMPARE(doc.routeHealth()->warnings(), 0);
    QCOMPARE(window.robotMapDock()->scene()->healthWarningItems(), size_t(0));

    doc.setWaypointOffset(1, Eigen::Vector2d(25.0, 0.0));
    QVERIFY2(doc.mission().has_value(), qPrintable(doc.conversionError()));
    const RouteHealth& health = *doc.routeHealth();
    QVERIFY(health.warnings() >= 1);
    const SegmentHealth* bad = nullptr;
    for (const auto& h : health.segments)
        if (h.warning && !bad)
            bad = &h;
    QVERIFY(bad && bad->longest_gap > 10.0);
    QVERIFY2(label->text().contains(QStringLiteral("⚠ segment %1").arg(bad->segment + 1)),
             qPrintable(label->text()));
    QVERIFY(label->text().contains(QStringLiteral("(limit 10 m)")));
    QCOMPARE(window.robotMapDock()->scene()->healthWarningItems(),
             static_cast<size_t>(health.warnings()));
    // Undo the offset: healthy again, nothing drawn.
    doc.undoStack()->undo();
    QCOMPARE(doc.routeHealth()->warnings(), 0);
    QCOMPARE(window.robotMapDock()->scene()->healthWarningItems(), size_t(0));
}

void StudioTest::hoverAndSelectionLinkTheViews() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openProject(writeSampleProject(QStringLiteral("link.waymark"))));
    QTest::qWait(0);
    const ProjectDocument& doc = *window.document();
    const UserMap& user = *doc.userMap();
    const RobotMap& robot = *doc.robotMap();
    auto recordIndices = [&](const std::vector<std::string>& ids) {
        std::vector<size_t> out;
        for (size_t i = 0; i < robot.lights.size(); ++i)
            if (std::find(ids.begin(), ids.end(), robot.lights[i].id) != ids.end())
                out.push_back(i);
        return out;
    };
    widgets::LightsLayerItem* robotLights = window.robotMapDock()->scene()->lights();
    widgets::LightsLayerItem* userLights = window.userMapScene()->lights();
    // The sample's crossing light seen twice: one user light, two records.
    size_t twice = user.lights.size();
    for (size_t i = 0; i < user.lights.size() && twice == user.lights.size(); ++i)
        if (user.lights[i].instances.size() == 2)
            twice = i;
    QVERIFY(twice < user.lights.size());
    const UserLight& light = user.lights[twice];

    // Hover the user light: its two records light up in the robot map, it in the user map.
    widgets::MapView* userView = window.userMapView();
    QTest::mouseMove(userView->viewport(),
                     userView->mapFromScene(QPointF(light.pose.x(), light.pose.y())));
    QCOMPARE(robotLights->highlighted(), recordIndices(light.instances));
    QCOMPARE(userLights->highlighted(), std::vector<size_t>{twice});
    // Away from every light: nothing highlighted.
    QTest::mouseMove(userView->viewport(), QPoint(2, 2));
    QVERIFY(robotLights->highlighted().empty());

    // Hover one record in the robot map: both records of its light, and the user light.
    widgets::MapView* robotView = window.robotMapDock()->view();
    const RobotMapLight& rec = *robot.findLight(light.instances[1]);
    QTest::mouseMove(robotView->viewport(),
                     robotView->mapFromScene(QPointF(rec.pose.x(), rec.pose.y())));
    QCOMPARE(robotLights->highlighted(), recordIndices(light.instances));
    QCOMPARE(userLights->highlighted(), std::vector<size_t>{twice});

    // A selected waypoint: its light and its record.
    ProjectDocument& edit = *window.document();
    edit.addWaypoint(Waypoint{user.lights[0].id, user.lights[0].instances[0], {}});
    edit.addWaypoint(Waypoint{light.id, light.instances[0], {}});
    window.routeTable()->selectRow(1);
    QCOMPARE(robotLights->highlighted(), recordIndices({light.instances[0]}));
    QCOMPARE(userLights->highlighted(), std::vector<size_t>{twice});
    // The selection stays while the cursor moves over empty parts of either map; hovering
    // another light shows that one, and leaving it brings the selection back.
    QTest::mouseMove(userView->viewport(), QPoint(2, 2));
    QTest::mouseMove(robotView->viewport(), QPoint(3, 3));
    QCOMPARE(robotLights->highlighted(), recordIndices({light.instances[0]}));
    QCOMPARE(userLights->highlighted(), std::vector<size_t>{twice});
    const size_t o = twice == 0 ? 1 : 0;
    const UserLight& other = user.lights[o];
    QTest::mouseMove(userView->viewport(),
                     userView->mapFromScene(QPointF(other.pose.x(), other.pose.y())));
    QCOMPARE(userLights->highlighted(), std::vector<size_t>{o});
    QCOMPARE(robotLights->highlighted(), recordIndices(other.instances));
    QTest::mouseMove(userView->viewport(), QPoint(2, 2));
    QCOMPARE(robotLights->highlighted(), recordIndices({light.instances[0]}));
    QCOMPARE(userLights->highlighted(), std::vector<size_t>{twice});
    // A selected mission step: every record of its landmarks' lights in the robot map, the
    // lights in the user map.
    QVERIFY(doc.mission().has_value());
    const auto& step0 = std::get<SegmentStep>(doc.mission()->steps.front());
    QVERIFY(!step0.lights.empty());
    std::vector<std::string> stepRecords;
    std::vector<size_t> stepUser;
    for (const auto& r : step0.lights) {
        const UserLight* l = user.lightOfInstance(r);
        QVERIFY(l);
        stepRecords.insert(stepRecords.end(), l->instances.begin(), l->instances.end());
        stepUser.push_back(static_cast<size_t>(l - user.lights.data()));
    }
    std::sort(stepUser.begin(), stepUser.end());
    stepUser.erase(std::unique(stepUser.begin(), stepUser.end()), stepUser.end());
    window.robotMapDock()->stepsTable()->selectRow(0);
    QCOMPARE(robotLights->highlighted(), recordIndices(stepRecords));
    QCOMPARE(userLights->highlighted(), stepUser);
    window.routeTable()->selectRow(0);
    window.routeTable()->selectRow(1);
    // ... and in the local view, when it shows that light (the window moved there).
    window.document()->setObservationPoint(QPointF(light.pose.x(), light.pose.y()));
    QCOMPARE(window.localView()->highlightedLights(), std::vector<std::string>{light.id});

    // The local view's window in the robot map: an outline around the records it shows.
    const QGraphicsItem* outline = window.robotMapDock()->scene()->localViewOutline();
    QVERIFY(outline);
    for (const auto& l : doc.localView().lights) {
        const RobotMapLight* r = robot.findLight(l.instance_id);
        QVERIFY(r);
        QVERIFY2(outline->contains(QPointF(r->pose.x(), r->pose.y())), l.instance_id.c_str());
    }
}

void StudioTest::theLiveRobotIsInEveryViewWithItsActiveStep() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openProject(writeSampleProject(QStringLiteral("live.waymark"))));
    ProjectDocument& doc = *window.document();
    const UserMap& user = *doc.userMap();
    doc.addWaypoint(Waypoint{user.lights[0].id, user.lights[0].instances[0], {}});
    doc.addWaypoint(Waypoint{user.lights[2].id, user.lights[2].instances[0], {}});
    QVERIFY(doc.mission().has_value());
    // The robot stands on a record the local view shows: there in the local view too.
    const LocalViewLight& shown = doc.localView().lights.front();
    const RobotMapLight& rec = *doc.robotMap()->findLight(shown.instance_id);
    protocol::TelemetryEvent e;
    e.state = protocol::RobotState::Navigating;
    e.pose = {rec.pose.x(), rec.pose.y(), 0.3};
    e.mission = protocol::MissionProgress{"m1", 0, 0.1};
    emit window.link()->telemetryReceived(e);
    const auto inView = window.localView()->robotInView();
    QVERIFY(inView.has_value());
    // ... and on the user map, carried through the nearest record.
    const auto onUser = doc.robotPoseOnUserMap(Pose2(rec.pose.x(), rec.pose.y(), 0.3));
    QVERIFY(onUser.has_value());
    const QGraphicsItem* robotOnUser = window.userMapScene()->robotItem();
    QVERIFY(robotOnUser && robotOnUser->isVisible());
    QVERIFY(std::hypot(robotOnUser->pos().x() - onUser->x(), robotOnUser->pos().y() - onUser->y()) <
            1e-6);
    QVERIFY2((inView->t - shown.pose.t).norm() < 1e-6,
             qPrintable(QStringLiteral("%1 %2").arg(inView->x()).arg(inView->y())));
    // A mission this studio did not upload (here: none was) has another numbering: no step is
    // highlighted for it (read_back_test shows the highlight for the console's own mission).
    QVERIFY(window.robotMapDock()->scene()->activeStepItem() == nullptr);

    // Following: a navigating robot near the edge of the local view's window moves the window
    // to it; with View → Follow the robot unchecked the window stays.
    const UserLight& distant =
        *std::max_element(doc.userMap()->lights.begin(), doc.userMap()->lights.end(),
                          [&](const UserLight& a, const UserLight& b) {
                              return (a.pose.t - doc.localView().centre).norm() <
                                     (b.pose.t - doc.localView().centre).norm();
                          });
    const RobotMapLight& distantRecord = *doc.robotMap()->findLight(distant.instances.front());
    auto* follow = window.findChild<QAction*>(QStringLiteral("followRobotAction"));
    QVERIFY(follow && follow->isChecked());
    const Eigen::Vector2d before = doc.localView().centre;
    e.pose = {distantRecord.pose.x(), distantRecord.pose.y(), 0.0};
    follow->setChecked(false);
    emit window.link()->telemetryReceived(e);
    QCOMPARE(doc.localView().centre, before);
    follow->setChecked(true);
    emit window.link()->telemetryReceived(e);
    QVERIFY2((doc.localView().centre - distant.pose.t).norm() < 1.0,
             qPrintable(QStringLiteral("%1 %2")
                            .arg(doc.localView().centre.x())
                            .arg(doc.localView().centre.y())));
    QVERIFY(window.localView()->robotInView().has_value());

    e.mission.reset();
    e.state = protocol::RobotState::Idle;
    e.pose = {rec.pose.x() + 500.0, rec.pose.y(), 0.0}; // far from every record shown
    emit window.link()->telemetryReceived(e);
    QVERIFY(window.robotMapDock()->scene()->activeStepItem() == nullptr);
    QVERIFY(!window.localView()->robotInView().has_value());
}

void StudioTest::clickInLocalViewAddsAnchoredWaypoint() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openProject(writeSampleProject(QStringLiteral("click.waymark"))));
    ProjectDocument* doc = window.document();
    widgets::LocalViewWidget* lv = window.localView();
    const LocalView& view = doc->localView();
    QVERIFY(!view.lights.empty());
    // The anchor light: the one nearest the observation point, inside the frame.
    const LocalViewLight shown = view.lights.front();
    QCOMPARE(shown.instance_id, view.anchor_instance);
    // Click 0.8 m right of and 0.4 m above the light as drawn.
    const QPointF target(shown.pose.x() + 0.8, shown.pose.y() + 0.4);
    const QPoint pixel = lv->mapFromScene(target);
    QVERIFY(lv->viewport()->rect().contains(pixel));
    const QPointF clicked = lv->mapToScene(pixel); // the map point of that pixel
    QTest::mouseClick(lv->viewport(), Qt::LeftButton, Qt::NoModifier, pixel);
    QCOMPARE(doc->currentRoute()->waypoints.size(), size_t(1));
    const Waypoint& w = doc->currentRoute()->waypoints[0];
    // Expected from the view as drawn, not from the production's click function: the anchor
    // light is the one clicked next to, through the record the view shows.
    QCOMPARE(w.light, shown.user_light);
    QVERIFY(w.instance);
    QCOMPARE(*w.instance, shown.instance_id);
    // The offset is the click's, in robot-map axes.
    const Eigen::Vector2d inView = shown.robot_to_view.rotation() * w.offset;
    QVERIFY2((inView - Eigen::Vector2d(clicked.x() - shown.pose.x(), clicked.y() - shown.pose.y()))
                     .norm() < 1e-6,
             qPrintable(QStringLiteral("%1 %2").arg(inView.x()).arg(inView.y())));
    QVERIFY(doc->isModified());
    QVERIFY(window.isWindowModified());
    // Undo and redo through the window's actions' stack.
    doc->undoStack()->undo();
    QCOMPARE(doc->currentRoute()->waypoints.size(), size_t(0));
    QVERIFY(!doc->isModified());
    doc->undoStack()->redo();
    QCOMPARE(doc->currentRoute()->waypoints.size(), size_t(1));
    // A second click and a drag: the drag moves the observation point, it adds nothing.
    QTest::mouseClick(lv->viewport(), Qt::LeftButton, Qt::NoModifier,
                      lv->mapFromScene(QPointF(shown.pose.x(), shown.pose.y())));
    QCOMPARE(doc->currentRoute()->waypoints.size(), size_t(2));
    QCOMPARE(window.routeTable()->model()->rowCount(), 2);
    const Eigen::Vector2d before = doc->view().centre;
    const QPoint from = lv->viewport()->rect().center();
    // The map under the cursor follows it: the point at the window's centre moves against
    // the drag, by the drag's length in map metres.
    const QPointF centreBefore = lv->mapToScene(from);
    const QPointF dragged = lv->mapToScene(from + QPoint(60, 30)) - centreBefore;
    const double onePixel = (lv->mapToScene(from + QPoint(1, 0)) - centreBefore).manhattanLength();
    QTest::mousePress(lv->viewport(), Qt::LeftButton, Qt::NoModifier, from);
    for (int k = 1; k <= 6; ++k)
        QTest::mouseMove(lv->viewport(), from + QPoint(10 * k, 5 * k));
    QTest::mouseRelease(lv->viewport(), Qt::LeftButton, Qt::NoModifier, from + QPoint(60, 30));
    QCOMPARE(doc->currentRoute()->waypoints.size(), size_t(2));
    const Eigen::Vector2d after = doc->view().centre;
    const Eigen::Vector2d expected(centreBefore.x() - dragged.x(), centreBefore.y() - dragged.y());
    QVERIFY2((after - before).norm() > 1e-6,
             qPrintable(QStringLiteral("the drag left the observation point at %1, %2")
                            .arg(before.x())
                            .arg(before.y())));
    QVERIFY2((after - expected).norm() < 3 * onePixel,
             qPrintable(QStringLiteral("dragged to %1, %2; expected %3, %4 (a pixel is %5 m)")
                            .arg(after.x())
                            .arg(after.y())
                            .arg(expected.x())
                            .arg(expected.y())
                            .arg(onePixel)));
}

void StudioTest::routeTableEditsOffsets() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openProject(writeSampleProject(QStringLiteral("table.waymark"))));
    ProjectDocument* doc = window.document();
    doc->addWaypoint(Waypoint{doc->userMap()->lights[0].id, std::nullopt, {}});
    doc->addWaypoint(Waypoint{doc->userMap()->lights[2].id, std::nullopt, {}});
    QAbstractItemModel* model = window.routeTable()->model();
    QCOMPARE(model->rowCount(), 2);
    QVERIFY(model->setData(model->index(1, widgets::RouteTableModel::OffsetX), 1.25));
    QCOMPARE(doc->currentRoute()->waypoints[1].offset.x(), 1.25);
    QCOMPARE(
        model->data(model->index(1, widgets::RouteTableModel::OffsetX), Qt::EditRole).toDouble(),
        1.25);
    doc->undoStack()->undo();
    QCOMPARE(doc->currentRoute()->waypoints[1].offset.x(), 0.0);
    QCOMPARE(
        model->data(model->index(1, widgets::RouteTableModel::OffsetX), Qt::EditRole).toDouble(),
        0.0);
}

QTEST_MAIN(StudioTest)
#include "studio_test.moc"
