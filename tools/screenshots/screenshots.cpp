// waymark-screenshots: the user guide's studio screenshots, made the way a user gets there.
// It opens the studio's main window, runs the tsukuba demo against a real simulated waymarkd
// (WAYMARKD, as the studio), draws the sample's "L to F" route, hovers the crossing M, uploads,
// drives the mission to its end and saves what the window shows at each step:
//   learning-live.png, demo-learned.png, route-editing.png, linked-views.png,
//   mission-driven.png, robot-map.png
// With --lang fr|ja it saves only the learned demo as studio-<lang>.png (--qm DIR: where
// waymark_<lang>.qm is, the build's app/studio). With --route-health it runs the dark-stretch
// demo instead (a corridor whose lights are missing for 16 m) and saves route-health.png: the
// sample's route drawn, the warned segment selected. Run it under Xvfb (DISPLAY) for the real
// window system, or offscreen.
//   waymark-screenshots --out docs/images [--lang fr --qm build/dev/app/studio]
#include "eval/route_from_via.hpp"
#include "sim/scenario.hpp"

#include "demo_session.hpp"
#include "live_learning.hpp"
#include "local_view_widget.hpp"
#include "main_window.hpp"
#include "map_view.hpp"
#include "project_document.hpp"
#include "robot_console.hpp"
#include "robot_link.hpp"
#include "robot_map_dock.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QLibraryInfo>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>

#include <cstdio>
#include <functional>

using namespace waymark;
using namespace waymark::studio;

namespace {

// Runs the event loop until `done` holds; false after `seconds` (the robot's clock is the
// demo's, sped up: these are generous limits, not timing).
bool waitFor(const std::function<bool()>& done, int seconds) {
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > seconds * 1000)
            return false;
        QTest::qWait(100);
    }
    return true;
}

bool save(QWidget* w, const QString& dir, const QString& name) {
    QTest::qWait(300); // let the views repaint after the last change
    const QString path = QDir(dir).filePath(name);
    const bool ok = w->grab().save(path);
    std::fprintf(stderr, "%s %s\n", ok ? "wrote" : "could not write", qPrintable(path));
    return ok;
}

QPushButton* button(QWidget* in, const QString& text) {
    for (auto* b : in->findChildren<QPushButton*>())
        if (b->text() == text)
            return b;
    return nullptr;
}

int fail(const char* why) {
    std::fprintf(stderr, "waymark-screenshots: %s\n", why);
    return 1;
}

} // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Waymark"));
    QApplication::setApplicationName(QStringLiteral("waymark-screenshots"));
    QCommandLineParser parser;
    parser.addHelpOption();
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Folder for the PNGs."),
                                 QStringLiteral("DIR"), QStringLiteral("."));
    const QCommandLineOption lang(QStringLiteral("lang"),
                                  QStringLiteral("Only the learned demo, in this language."),
                                  QStringLiteral("LANG"));
    const QCommandLineOption qm(QStringLiteral("qm"), QStringLiteral("Where waymark_LANG.qm is."),
                                QStringLiteral("DIR"), QStringLiteral("."));
    const QCommandLineOption health(QStringLiteral("route-health"),
                                    QStringLiteral("Only the route health picture."));
    parser.addOptions({out, lang, qm, health});
    parser.process(app);
    // A saved layout of the user's must not change the pictures.
    QTemporaryDir settings;
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    if (parser.isSet(lang)) {
        const QLocale locale(parser.value(lang));
        QLocale::setDefault(locale);
        auto* qt = new QTranslator(&app);
        if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                     QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
            QApplication::installTranslator(qt);
        auto* ours = new QTranslator(&app);
        if (!ours->load(locale, QStringLiteral("waymark"), QStringLiteral("_"), parser.value(qm)))
            return fail("no waymark_LANG.qm in the --qm folder");
        QApplication::installTranslator(ours);
    }
    const QString dir = parser.value(out);

    MainWindow window;
    window.resize(1600, 960);
    window.show();
    const QString sample =
        parser.isSet(health) ? QStringLiteral("dark-stretch") : QStringLiteral("tsukuba");
    const QString scenarioPath = DemoSession::resourceDir() + QStringLiteral("/scenarios/") +
                                 sample + QStringLiteral(".scenario.json");
    window.startDemo(40.0, scenarioPath);
    ProjectDocument& doc = *window.document();
    const bool all = !parser.isSet(lang) && !parser.isSet(health);
    // Learning in progress: the robot map grows in its view (17 records, about a quarter of
    // the tour).
    if (all) {
        if (!waitFor([&] { return window.liveLearning()->map().lights.size() >= 17; }, 600))
            return fail("no live map while learning");
        if (!save(&window, dir, QStringLiteral("learning-live.png")))
            return 1;
    }
    if (!waitFor([&] { return doc.userMap() != nullptr; }, 600))
        return fail("the demo learned no map");
    QTest::qWait(1500); // the console reconnects to the demo robot
    if (parser.isSet(lang))
        return save(&window, dir, QStringLiteral("studio-%1.png").arg(parser.value(lang))) ? 0 : 1;
    if (all && !save(&window, dir, QStringLiteral("demo-learned.png")))
        return 1;

    // tsukuba's route "L to F" (through the crossing M, held twice in the robot map), or the
    // dark stretch's only route.
    const Scenario scenario = loadScenario(scenarioPath.toStdString());
    const ScenarioRoute* lToF = scenario.routes.empty() ? nullptr : &scenario.routes.front();
    for (const auto& r : scenario.routes)
        if (r.name == "L to F")
            lToF = &r;
    if (!lToF)
        return fail("the sample has no route");
    const Route route = routeFromVia(*lToF, scenario.world, *doc.robotMap(), *doc.userMap(), {});
    for (const Waypoint& w : route.waypoints)
        doc.addWaypoint(w);
    if (!doc.mission())
        return fail("the route did not convert");
    const UserLight* second = doc.userMap()->findLight(route.waypoints.at(1).light);
    doc.setObservationPoint(QPointF(second->pose.x(), second->pose.y()));
    if (parser.isSet(health)) {
        // The first step the route health warns about, selected: lit in all three views.
        const SegmentHealth* warned = nullptr;
        if (doc.routeHealth())
            for (const auto& seg : doc.routeHealth()->segments)
                if (seg.warning && !warned)
                    warned = &seg;
        if (!warned)
            return fail("no route health warning on the dark stretch");
        window.robotMapDock()->stepsTable()->selectRow(static_cast<int>(warned->step));
        return save(&window, dir, QStringLiteral("route-health.png")) ? 0 : 1;
    }
    window.routeTable()->selectRow(1);
    if (!save(&window, dir, QStringLiteral("route-editing.png")))
        return 1;

    // Hover a light seen twice off the route (a crossing such as C): its two records light up
    // in the robot map. The selection is cleared first, so that only the hover is lit.
    const UserLight* twice = nullptr;
    for (const auto& l : doc.userMap()->lights) {
        bool onRoute = false;
        for (const Waypoint& w : route.waypoints)
            onRoute = onRoute || w.light == l.id;
        if (l.instances.size() == 2 && !onRoute && !twice)
            twice = &l;
    }
    window.routeTable()->clearSelection();
    window.routeTable()->setCurrentIndex(QModelIndex());
    if (twice) {
        widgets::MapView* user = window.userMapView();
        QTest::mouseMove(user->viewport(),
                         user->mapFromScene(QPointF(twice->pose.x(), twice->pose.y())));
        if (!save(&window, dir, QStringLiteral("linked-views.png")))
            return 1;
        QTest::mouseMove(user->viewport(), QPoint(2, 2));
    }

    // Drive it: the robot stands at L after the tour.
    auto* console = window.findChild<RobotConsole*>(QStringLiteral("robotConsole"));
    QPushButton* atStart =
        console ? button(console, QStringLiteral("Robot is at route start")) : nullptr;
    QPushButton* upload = console ? button(console, QStringLiteral("Upload")) : nullptr;
    QPushButton* start = console ? button(console, QStringLiteral("Start")) : nullptr;
    if (!atStart || !upload || !start)
        return fail("no console buttons");
    if (!waitFor([&] { return upload->isEnabled(); }, 60))
        return fail("upload stays disabled");
    QTest::mouseClick(atStart, Qt::LeftButton);
    QTest::mouseClick(upload, Qt::LeftButton);
    if (!waitFor([&] { return !console->missionId().isEmpty() && start->isEnabled(); }, 60))
        return fail("the mission was not accepted");
    bool done = false;
    QObject::connect(window.link(), &RobotLink::missionEventReceived, &app,
                     [&](const protocol::MissionEvent& e) {
                         done = done || e.state != protocol::MissionState::Running;
                     });
    QTest::mouseClick(start, Qt::LeftButton);
    if (!waitFor([&] { return done; }, 900))
        return fail("the mission did not end");
    if (!save(&window, dir, QStringLiteral("mission-driven.png")))
        return 1;
    // The robot map dock floated and enlarged, as a user looks at the distorted map closely.
    RobotMapDock* robotDock = window.robotMapDock();
    robotDock->setFloating(true);
    robotDock->resize(1000, 860);
    QTest::qWait(300);
    robotDock->view()->fitToContent();
    return save(robotDock, dir, QStringLiteral("robot-map.png")) ? 0 : 1;
}
