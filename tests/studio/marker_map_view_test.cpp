// The marker map view: the scene built from two hand-made global maps (item counts, arrows
// along the face yaw, maps side by side), a click that sets a destination and plans the path,
// and a corrupt file that leaves the dock unchanged.
#include "test_support.hpp"

#include "main_window.hpp"
#include "map_items.hpp"
#include "map_view.hpp"
#include "marker_map_dock.hpp"
#include "marker_map_scene.hpp"
#include "project_document.hpp"
#include "project_file.hpp"

#include "markers/marker_map_io.hpp"

#include <QAction>
#include <QFile>
#include <QGraphicsLineItem>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include <cmath>

using namespace waymark;
using namespace waymark::studio;
using namespace waymark::widgets;

class MarkerMapViewTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void sceneBuildsEveryLayer();
    void arrowsFollowTheFaceYaw();
    void mapsAreDrawnSideBySide();
    void closeLabelsTakeTurns();
    void clickSetsTheDestinationAndPlansThePath();
    void pathStartsFromTheRobotWhenItsPoseIsKnown();
    void corruptFileLeavesTheDockUnchanged();
    void mainWindowOffersTheMarkerMap();
    void theMarkerMapIsPartOfTheProjectWithUndo();

  private:
    QString writeSample();
    QTemporaryDir dir_;
};

namespace {

MappedCode code(const std::string& label, double x, double y, double yaw) {
    MappedCode c;
    c.label = label;
    c.pose = Pose2(x, y, yaw);
    c.height_m = 0.55;
    c.size_m = 0.08;
    c.samples = 15;
    return c;
}

// Two unconnected parts: a corridor of four points (P1..P4, a chain) and a room of two.
MarkerMap sampleMarkerMap() {
    MarkerMap m;
    GlobalMap a;
    a.id = 0;
    a.observation_points = {{"P1", Pose2(0, 0, 0)},
                            {"P2", Pose2(2, 0, 0)},
                            {"P3", Pose2(4, 0, 0)},
                            {"P4", Pose2(4, 2, M_PI / 2)}};
    for (const auto& c :
         {code("A01", 1, 1, -M_PI / 2), code("A02", 3, 1, -M_PI / 2), code("A03", 5, 1, M_PI)})
        a.codes[c.label] = c;
    a.links = {{"P1", "P2"}, {"P2", "P3"}, {"P3", "P4"}};
    a.joins = {{"P1", "P2", "A01"}, {"P2", "P3", "A02"}, {"P3", "P4", "A03"}};
    a.annotations = {Annotation{"open the door", Eigen::Vector2d(4, 1)}};
    GlobalMap b;
    b.id = 1;
    b.observation_points = {{"Q1", Pose2(0, 0, 0)}, {"Q2", Pose2(1.5, 0, 0)}};
    for (const auto& c : {code("B01", 0.7, 1, -M_PI / 2), code("B02", 2, -1, M_PI / 2)})
        b.codes[c.label] = c;
    b.links = {{"Q1", "Q2"}};
    b.joins = {{"Q1", "Q2", "B01"}};
    m.global_maps = {a, b};
    // The file names every point in a local map too (their codes do not matter here).
    for (const GlobalMap* g : {&a, &b})
        for (const auto& [name, pose] : g->observation_points)
            m.local_maps.push_back(LocalMap{name, {}, {}});
    return m;
}

const CodeArrowItem* codeItem(const MarkerMapScene& scene, const QString& label) {
    for (const CodeArrowItem* item : scene.codeItems())
        if (item->label() == label)
            return item;
    return nullptr;
}

bool near(const QPointF& a, const QPointF& b, double tol = 1e-6) {
    return std::hypot(a.x() - b.x(), a.y() - b.y()) < tol;
}

} // namespace

void MarkerMapViewTest::initTestCase() {
    test_support::isolateSettings();
    QVERIFY(dir_.isValid());
}

QString MarkerMapViewTest::writeSample() {
    const QString path = dir_.filePath(QStringLiteral("sample.marker-map.json"));
    saveMarkerMap(sampleMarkerMap(), path.toStdString());
    return path;
}

void MarkerMapViewTest::sceneBuildsEveryLayer() {
    const MarkerMap m = sampleMarkerMap();
    MarkerMapScene scene;
    scene.setMarkerMap(&m);
    QCOMPARE(scene.mapCount(), 2);
    QCOMPARE(scene.codeItems().size(), size_t(5));
    QCOMPARE(scene.pointItems().size(), size_t(6));
    QCOMPARE(scene.linkItems().size(), size_t(4));
    QCOMPARE(scene.annotationItems().size(), size_t(1));
    QCOMPARE(scene.annotationItems().front()->text(), QStringLiteral("open the door"));
    // Links are dashed lines between the points they join.
    const QGraphicsLineItem* link = scene.linkItems().front();
    QCOMPARE(link->pen().style(), Qt::DashLine);
    QVERIFY(near(link->mapToScene(link->line().p1()), QPointF(0, 0)));
    QVERIFY(near(link->mapToScene(link->line().p2()), QPointF(2, 0)));
    // Rebuilding replaces the layers instead of adding to them; one map only is fine too.
    scene.setMaps({&m.global_maps[1]});
    QCOMPARE(scene.mapCount(), 1);
    QCOMPARE(scene.codeItems().size(), size_t(2));
    QCOMPARE(scene.pointItems().size(), size_t(2));
    scene.setMarkerMap(nullptr);
    QCOMPARE(scene.mapCount(), 0);
    QVERIFY(!scene.sceneToMap(QPointF(0, 0)));
}

void MarkerMapViewTest::arrowsFollowTheFaceYaw() {
    const MarkerMap m = sampleMarkerMap();
    MarkerMapScene scene;
    scene.setMarkerMap(&m);
    // A01 looks toward -y: the arrow tip lies kArrow below the centre, the face bar across x.
    const CodeArrowItem* a01 = codeItem(scene, QStringLiteral("A01"));
    QVERIFY(a01);
    QCOMPARE(a01->rotation(), -90.0);
    QVERIFY(near(a01->mapToScene(QPointF(CodeArrowItem::kArrow, 0)),
                 QPointF(1, 1 - CodeArrowItem::kArrow)));
    QVERIFY(near(a01->mapToScene(QPointF(0, CodeArrowItem::kBar / 2)),
                 QPointF(1 + CodeArrowItem::kBar / 2, 1)));
    // A03 looks toward -x.
    const CodeArrowItem* a03 = codeItem(scene, QStringLiteral("A03"));
    QVERIFY(a03);
    QVERIFY(near(a03->mapToScene(QPointF(CodeArrowItem::kArrow, 0)),
                 QPointF(5 - CodeArrowItem::kArrow, 1)));
    // B02 (second map) looks toward +y, from the second map's shifted origin.
    const CodeArrowItem* b02 = codeItem(scene, QStringLiteral("B02"));
    QVERIFY(b02);
    const QPointF o = scene.mapOffset(1);
    QVERIFY(near(b02->mapToScene(QPointF(CodeArrowItem::kArrow, 0)),
                 o + QPointF(2, -1 + CodeArrowItem::kArrow)));
}

void MarkerMapViewTest::mapsAreDrawnSideBySide() {
    const MarkerMap m = sampleMarkerMap();
    MarkerMapScene scene;
    scene.setMarkerMap(&m);
    QCOMPARE(scene.mapOffset(0), QPointF(0, 0));
    QCOMPARE(scene.mapOffset(1).y(), 0.0);
    // The second box starts kGap right of the first one's content box.
    QVERIFY(scene.mapOffset(1).x() > 5 + MarkerMapScene::kGap);
    for (const ObservationPointItem* p : scene.pointItems())
        if (p->name().startsWith(QLatin1Char('Q')))
            QVERIFY(p->scenePos().x() > 5 + MarkerMapScene::kGap);
    const auto hit = scene.sceneToMap(scene.mapToScene(1, Eigen::Vector2d(1.5, 0.2)));
    QVERIFY(hit);
    QCOMPARE(hit->first, 1);
    QVERIFY((hit->second - Eigen::Vector2d(1.5, 0.2)).norm() < 1e-9);
    // A point left of everything belongs to the nearest box, the first map.
    QCOMPARE(scene.sceneToMap(QPointF(-50, 0))->first, 0);
}

void MarkerMapViewTest::closeLabelsTakeTurns() {
    GlobalMap g;
    g.observation_points = {
        {"PA", Pose2(0, 0, 0)}, {"PB", Pose2(0.5, 0, 0)}, {"PC", Pose2(1.0, 0, 0)}};
    g.codes = {{"X1", code("X1", 0, 1, 0)}, {"X2", code("X2", 0.2, 1, 0)}};
    MarkerMapScene scene;
    scene.setMaps({&g});
    // The first code's label shows from the usual zoom; the one 20 cm on waits until they part.
    const CodeArrowItem* x1 = codeItem(scene, QStringLiteral("X1"));
    const CodeArrowItem* x2 = codeItem(scene, QStringLiteral("X2"));
    QCOMPARE(x1->labelZoom(), CodeArrowItem::kLabelZoom);
    QVERIFY(x2->labelZoom() > 3 * CodeArrowItem::kLabelZoom);
    // Names in a row alternate above and below before they have to wait.
    const auto& points = scene.pointItems();
    QCOMPARE(points[0]->labelZoom(), ObservationPointItem::kLabelZoom);
    QVERIFY(!points[0]->labelBelow());
    QCOMPARE(points[1]->labelZoom(), ObservationPointItem::kLabelZoom);
    QVERIFY(points[1]->labelBelow());
    QVERIFY(points[2]->labelZoom() > ObservationPointItem::kLabelZoom);
}

void MarkerMapViewTest::clickSetsTheDestinationAndPlansThePath() {
    ProjectDocument doc;
    MarkerMapDock dock(&doc);
    QSignalSpy messages(&dock, &MarkerMapDock::message);
    dock.resize(900, 600);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    QVERIFY(dock.openMarkerMap(writeSample()));
    QTRY_VERIFY(dock.view()->pixelsPerMetre() > 20);
    QVERIFY(dock.legend()->text().contains(QStringLiteral("side by side")));

    // A click near P4 in the first map: the path from the first point, P1, through P2, P3, P4.
    const QPoint at = dock.view()->mapFromScene(dock.scene()->mapToScene(0, {4.2, 2.4}));
    messages.clear();
    QTest::mouseClick(dock.view()->viewport(), Qt::LeftButton, {}, at);
    QCOMPARE(dock.plannedPoints(), (std::vector<std::string>{"P1", "P2", "P3", "P4"}));
    QCOMPARE(messages.size(), 1);
    const QString text = messages.front().at(0).toString();
    QVERIFY2(text.startsWith(QStringLiteral("Destination: 4.")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("(map 1)")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("P1 → P2 → P3 → P4")), qPrintable(text));
    QCOMPARE(messages.front().at(1).toBool(), false);
    // Polyline, dots for the four points, the destination ring.
    QCOMPARE(dock.scene()->pathItems().size(), size_t(6));

    // "Send the robot here" asks for a mission to that destination, in that map.
    QPushButton* send = nullptr;
    for (auto* b : dock.findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Send the robot here"))
            send = b;
    QVERIFY(send && send->isEnabled());
    QSignalSpy requested(&dock, &MarkerMapDock::destinationRequested);
    QTest::mouseClick(send, Qt::LeftButton);
    QCOMPARE(requested.size(), 1);
    const MarkerMap sample = loadMarkerMap(writeSample().toStdString());
    QCOMPARE(requested.at(0).at(0).toInt(), sample.global_maps[0].id);
    const auto first = requested.at(0).at(1).value<Eigen::Vector2d>();
    QVERIFY2((first - Eigen::Vector2d(4.2, 2.4)).norm() < 0.2,
             qPrintable(QStringLiteral("%1, %2").arg(first.x()).arg(first.y())));

    // A click in the second map plans there, and sends there.
    const QPoint other = dock.view()->mapFromScene(dock.scene()->mapToScene(1, {1.8, -0.3}));
    QTest::mouseClick(dock.view()->viewport(), Qt::LeftButton, {}, other);
    QCOMPARE(dock.plannedPoints(), (std::vector<std::string>{"Q1", "Q2"}));
    QVERIFY(messages.back().at(0).toString().contains(QStringLiteral("(map 2)")));
    QTest::mouseClick(send, Qt::LeftButton);
    QCOMPARE(requested.size(), 2);
    QCOMPARE(requested.at(1).at(0).toInt(), sample.global_maps[1].id);
}

void MarkerMapViewTest::pathStartsFromTheRobotWhenItsPoseIsKnown() {
    ProjectDocument doc;
    MarkerMapDock dock(&doc);
    QVERIFY(dock.openMarkerMap(writeSample()));
    dock.setRobotPose(Pose2(2.1, 0.1, 0.0), 0);
    QVERIFY(dock.scene()->robotItem()->isVisible());
    QVERIFY(dock.setDestination(0, {4.1, 2.5}));
    QCOMPARE(dock.plannedPoints(), (std::vector<std::string>{"P2", "P3", "P4"}));
    // The robot's position, three dots... : polyline + 3 dots + robot start dot + ring.
    QCOMPARE(dock.scene()->pathItems().size(), size_t(6));
    dock.setRobotPose(std::nullopt);
    QVERIFY(!dock.scene()->robotItem()->isVisible());
}

void MarkerMapViewTest::corruptFileLeavesTheDockUnchanged() {
    ProjectDocument doc;
    MarkerMapDock dock(&doc);
    const QString good = writeSample();
    QVERIFY(dock.openMarkerMap(good));
    const QString title = dock.windowTitle();
    const QString legend = dock.legend()->text();
    const size_t codes = dock.scene()->codeItems().size();

    const QString bad = dir_.filePath(QStringLiteral("corrupt.json"));
    {
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({ "format": "waymark-marker-map", "version": 1, "local_maps": [ { "obs)");
    }
    QSignalSpy messages(&dock, &MarkerMapDock::message);
    QVERIFY(!dock.openMarkerMap(bad));
    QCOMPARE(messages.size(), 1);
    QCOMPARE(messages.front().at(1).toBool(), true);
    const QString text = messages.front().at(0).toString();
    QVERIFY2(text.contains(QStringLiteral("corrupt.json")), qPrintable(text));
    QCOMPARE(dock.filePath(), good);
    QCOMPARE(dock.windowTitle(), title);
    QCOMPARE(dock.legend()->text(), legend);
    QCOMPARE(dock.scene()->codeItems().size(), codes);
    QCOMPARE(dock.markerMap()->global_maps.size(), size_t(2));

    // A well-formed file of another format is refused the same way.
    const QString wrong = dir_.filePath(QStringLiteral("wrong.json"));
    {
        QFile f(wrong);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({ "format": "waymark-route", "version": 1, "name": "x", "waypoints": [] })");
    }
    QVERIFY(!dock.openMarkerMap(wrong));
    QCOMPARE(dock.filePath(), good);
}

void MarkerMapViewTest::mainWindowOffersTheMarkerMap() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto* action = window.findChild<QAction*>(QStringLiteral("openMarkerMapAction"));
    QVERIFY(action);
    QVERIFY(window.markerMapDock());
    QVERIFY(!window.markerMapDock()->openMarkerMap(dir_.filePath(QStringLiteral("none.json"))));
    QVERIFY(window.lastMessage().contains(QStringLiteral("none.json")));
    QVERIFY(window.markerMapDock()->openMarkerMap(writeSample()));
    QVERIFY(window.markerMapDock()->isVisible());
    QVERIFY(window.lastMessage().contains(QStringLiteral("sample.marker-map.json")));
}

// The marker map is the project's: opening one is an undo step, and it is saved in and read
// back from the .waymark file.
void MarkerMapViewTest::theMarkerMapIsPartOfTheProjectWithUndo() {
    ProjectDocument doc;
    MarkerMapDock dock(&doc);
    QVERIFY(!dock.markerMap());
    QVERIFY(dock.scene()->codeItems().empty());
    QVERIFY(dock.openMarkerMap(writeSample()));
    QVERIFY(doc.markerMap());
    QVERIFY(doc.isModified());
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Set marker map"));
    const size_t codes = dock.scene()->codeItems().size();
    QVERIFY(codes > 0);
    QVERIFY(dock.windowTitle().contains(QStringLiteral("sample.marker-map.json")));

    doc.undoStack()->undo();
    QVERIFY(!doc.markerMap());
    QVERIFY(!dock.markerMap());
    QVERIFY(dock.scene()->codeItems().empty());
    QCOMPARE(dock.windowTitle(), QStringLiteral("Marker map"));
    QVERIFY(!dock.setDestination(0, {1.0, 0.0})); // nothing to plan on
    doc.undoStack()->redo();
    QCOMPARE(dock.scene()->codeItems().size(), codes);
    QVERIFY(dock.setDestination(0, {4.1, 2.5}));

    // Saved in the project file, read back by another document and its dock.
    const QString path = dir_.filePath(QStringLiteral("markers.waymark"));
    QString error;
    QVERIFY2(doc.save(path, &error), qPrintable(error));
    QVERIFY(!doc.isModified());
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const ProjectData data = parseProject(file.readAll().toStdString(), "markers.waymark");
    QVERIFY(data.marker_map);
    QCOMPARE(data.marker_map->global_maps.size(), size_t(2));
    ProjectDocument reopened;
    MarkerMapDock shown(&reopened);
    QVERIFY2(reopened.open(path, &error), qPrintable(error));
    QVERIFY(!reopened.isModified());
    QCOMPARE(shown.scene()->codeItems().size(), codes);
    QVERIFY(shown.windowTitle().contains(QStringLiteral("markers.waymark")));
}

QTEST_MAIN(MarkerMapViewTest)
#include "marker_map_view_test.moc"
