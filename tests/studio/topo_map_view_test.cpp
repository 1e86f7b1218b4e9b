// The topological map view and dock: the items drawn for a hand-made map (three nodes, three
// branches, one stub), a click on a branch that names the place, a double click that asks for
// a name, renaming as an undoable edit of the project, names kept by exporting and reopening
// the map file and by saving and reopening the project, a malformed file that leaves the dock
// unchanged, and the belief bars.
#include "test_support.hpp"

#include "main_window.hpp"
#include "project_document.hpp"
#include "topo_belief_bars.hpp"
#include "topo_map_dock.hpp"
#include "topo_map_items.hpp"
#include "topo_map_view.hpp"

#include "base/json_file.hpp"
#include "topo/topo_map_io.hpp"

#include <QAction>
#include <QFile>
#include <QGraphicsScene>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <cmath>

using namespace waymark;
using namespace waymark::studio;
using namespace waymark::widgets;

namespace {

// Joins node `a` by port `pa` to node `b` by port `pb` with a branch of `length` m.
void link(TopoMap& m, int a, int pa, int b, int pb, double length) {
    const int id = m.addStub(a, pa);
    m.branches[size_t(id)].ends[1] = {b, pb};
    m.branches[size_t(id)].length = length;
    m.branches[size_t(id)].traversals = 1;
    m.nodes[size_t(b)].ports[size_t(pb)] = id;
}

// n1 (0,0) —10 m east— n2 (10,0) —8 m north— n3 (10,8); n1 north then east to n3 (15 m, a
// curve); an unexplored corridor east of n3.
TopoMap sampleTopoMap() {
    TopoMap m;
    m.addNode({0, 0});
    m.addNode({10, 0});
    m.addNode({10, 8});
    link(m, 0, 0, 1, 2, 10.0);
    link(m, 1, 1, 2, 3, 8.0);
    link(m, 0, 1, 2, 2, 15.0);
    m.addStub(2, 0);
    return m;
}

QPoint viewportPoint(const TopoMapView& view, double x, double y) {
    return view.mapFromScene(QPointF(x, y));
}

} // namespace

class TopoMapViewTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test_support::isolateSettings(); }
    void theSceneHoldsNodesBranchesAndStubs();
    void aClickOnABranchNamesThePlace();
    void aDoubleClickOnANodeAsksForAName();
    void theRobotIsAnArrowOnItsBranch();
    void renamingIsUndoable();
    void aTakenNameIsRefused();
    void savingAndReopeningKeepsTheNames();
    void aMalformedFileLeavesTheMapUnchanged();
    void aPickedPlaceIsSentWithTheRobotsLabels();
    void theProjectFileKeepsTheMapItsNamesAndTheRobotsLabels();
    void beliefBarsAreSortedLargestFirst();
    void theMainWindowOffersTheTopologicalMap();

  private:
    QTemporaryDir dir_;
};

void TopoMapViewTest::theSceneHoldsNodesBranchesAndStubs() {
    TopoMapView view;
    view.setMap(sampleTopoMap());
    QCOMPARE(view.nodeItems().size(), size_t(3));
    QCOMPARE(view.branchItems().size(), size_t(3));
    QCOMPARE(view.stubItems().size(), size_t(1));
    // Types seen arriving eastward: n1 has outlets left (north) and front (east): Y6.
    QCOMPARE(view.nodeItems()[0]->label(), QStringLiteral("n1 · Y6"));
    QCOMPARE(view.nodeItems()[1]->label(), QStringLiteral("n2 · Y4"));
    QCOMPARE(view.nodeItems()[2]->label(), QStringLiteral("n3 · Y3"));
    QStringList lengths;
    for (const TopoBranchItem* b : view.branchItems())
        lengths << b->lengthText();
    QCOMPARE(lengths, (QStringList{"10.0 m", "8.0 m", "15.0 m"}));
    // The items are in the scene; the stub starts at n3 and points east.
    int inScene = 0;
    for (QGraphicsItem* item : view.scene()->items())
        inScene += dynamic_cast<TopoNodeItem*>(item) || dynamic_cast<TopoBranchItem*>(item) ||
                   dynamic_cast<TopoStubItem*>(item);
    QCOMPARE(inScene, 7);
    const QPainterPath stub = view.stubItems()[0]->path();
    QCOMPARE(stub.pointAtPercent(0), QPointF(10, 8));
    QVERIFY(stub.pointAtPercent(1).x() > 10.4);
    QCOMPARE(stub.pointAtPercent(1).y(), 8.0);
    // A branch of unknown length says so.
    TopoMap unknown = sampleTopoMap();
    unknown.branches[0].length = std::numeric_limits<double>::quiet_NaN();
    view.setMap(unknown);
    QCOMPARE(view.branchItems()[0]->lengthText(), QStringLiteral("? m"));
}

void TopoMapViewTest::aClickOnABranchNamesThePlace() {
    TopoMapView view;
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setMap(sampleTopoMap());
    view.fitToContent();
    QSignalSpy places(&view, &TopoMapView::placeClicked);
    const double slack = 2.0 / view.pixelsPerMetre(); // pixel rounding of the click

    // The midpoint of n2—n3: 4 m from n2 (the nearer end on a tie is end 0).
    QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, viewportPoint(view, 10, 4));
    QCOMPARE(places.size(), 1);
    QCOMPARE(places[0][0].toString(), QStringLiteral("n2"));
    QCOMPARE(places[0][1].toString(), QStringLiteral("n3"));
    QVERIFY(std::abs(places[0][2].toDouble() - 4.0) < slack);

    // A quarter along n1—n2 from n1, then three quarters: measured from the nearer end.
    QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, viewportPoint(view, 2.5, 0.1));
    QCOMPARE(places.size(), 2);
    QCOMPARE(places[1][0].toString(), QStringLiteral("n1"));
    QCOMPARE(places[1][1].toString(), QStringLiteral("n2"));
    QVERIFY(std::abs(places[1][2].toDouble() - 2.5) < slack);
    QVERIFY(std::abs(places[1][3].toPointF().y()) < slack); // projected onto the branch
    QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, viewportPoint(view, 7.5, 0));
    QCOMPARE(places.size(), 3);
    QCOMPARE(places[2][0].toString(), QStringLiteral("n2"));
    QCOMPARE(places[2][1].toString(), QStringLiteral("n1"));
    QVERIFY(std::abs(places[2][2].toDouble() - 2.5) < slack);

    // Nodes, stubs and empty space are no place.
    QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, viewportPoint(view, 0, 0));
    QTest::mouseClick(view.viewport(), Qt::LeftButton, {},
                      viewportPoint(view, 10 + view.stubLength() / 2, 8));
    QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, viewportPoint(view, 5, -3));
    QCOMPARE(places.size(), 3);
}

void TopoMapViewTest::aDoubleClickOnANodeAsksForAName() {
    TopoMapView view;
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setMap(sampleTopoMap());
    view.fitToContent();
    QSignalSpy renames(&view, &TopoMapView::renameRequested);
    QSignalSpy places(&view, &TopoMapView::placeClicked);
    QTest::mouseDClick(view.viewport(), Qt::LeftButton, {}, viewportPoint(view, 10, 8));
    QCOMPARE(renames.size(), 1);
    QCOMPARE(renames[0][0].toInt(), 2);
    QCOMPARE(places.size(), 0);
}

void TopoMapViewTest::theRobotIsAnArrowOnItsBranch() {
    TopoMapView view;
    view.setMap(sampleTopoMap());
    QVERIFY(!view.robotItem()->isVisible());
    view.setRobotState(TopoState{0, 1}); // n1 → n2: past the middle, toward n2
    QVERIFY(view.robotItem()->isVisible());
    QVERIFY(view.robotItem()->pos().x() > 5.0);
    QVERIFY(std::abs(view.robotItem()->pos().y()) < 1e-6);
    view.setRobotState(TopoState{0, 0});
    QVERIFY(view.robotItem()->pos().x() < 5.0);
    view.setRobotState(TopoState{42, 0}); // no such branch
    QVERIFY(!view.robotItem()->isVisible());
}

void TopoMapViewTest::renamingIsUndoable() {
    ProjectDocument doc;
    TopoMapDock dock(&doc);
    dock.showTopoMap(sampleTopoMap(), QStringLiteral("loop"), QStringLiteral("test"));
    QVERIFY(dock.renameNode(0, QStringLiteral("  lab ")));
    QCOMPARE(dock.topoMap().label(0), std::string("lab"));
    QCOMPARE(dock.view()->nodeItems()[0]->label(), QStringLiteral("lab · Y6"));
    QVERIFY(doc.isModified()); // the project's edit: its title shows it
    QCOMPARE(dock.undoStack(), doc.undoStack());
    dock.undoStack()->undo();
    QCOMPARE(dock.topoMap().label(0), std::string("n1"));
    QCOMPARE(dock.view()->nodeItems()[0]->label(), QStringLiteral("n1 · Y6"));
    dock.undoStack()->redo();
    QCOMPARE(dock.topoMap().label(0), std::string("lab"));
    // An empty name gives the node its "n<k>" label back, also one step.
    QVERIFY(dock.renameNode(0, QString()));
    QCOMPARE(dock.topoMap().label(0), std::string("n1"));
    QCOMPARE(dock.undoStack()->count(), 3); // the map, then two renames
    // Undoing the map's arrival leaves the project without one.
    dock.undoStack()->undo();
    dock.undoStack()->undo();
    dock.undoStack()->undo();
    QVERIFY(!dock.hasMap());
    QVERIFY(!doc.topoMap());
    QCOMPARE(dock.view()->nodeItems().size(), size_t(0));
    dock.undoStack()->redo();
    QCOMPARE(dock.mapId(), QStringLiteral("loop"));
}

void TopoMapViewTest::aTakenNameIsRefused() {
    ProjectDocument doc;
    TopoMapDock dock(&doc);
    dock.showTopoMap(sampleTopoMap(), QStringLiteral("loop"), QStringLiteral("test"));
    QVERIFY(dock.renameNode(0, QStringLiteral("lab")));
    QSignalSpy messages(&dock, &TopoMapDock::message);
    QVERIFY(!dock.renameNode(1, QStringLiteral("lab")));
    QVERIFY(!dock.renameNode(1, QStringLiteral("n3"))); // n3's label
    QCOMPARE(messages.size(), 2);
    QVERIFY(messages[0][1].toBool());
    QCOMPARE(dock.topoMap().label(1), std::string("n2"));
    QCOMPARE(dock.undoStack()->count(), 2); // the map and the one rename
}

void TopoMapViewTest::savingAndReopeningKeepsTheNames() {
    ProjectDocument doc;
    TopoMapDock dock(&doc);
    dock.showTopoMap(sampleTopoMap(), QStringLiteral("loop"), QStringLiteral("test"));
    QVERIFY(dock.renameNode(0, QStringLiteral("lab")));
    QVERIFY(dock.renameNode(2, QStringLiteral("lift")));
    const QString path = dir_.filePath(QStringLiteral("named.json"));
    QVERIFY(dock.saveTopoMap(path));
    // An export: the project itself is still unsaved.
    QVERIFY(doc.isModified());

    ProjectDocument otherDoc;
    TopoMapDock other(&otherDoc);
    QVERIFY(other.openTopoMap(path));
    QCOMPARE(other.mapId(), QStringLiteral("loop"));
    QCOMPARE(other.topoMap().label(0), std::string("lab"));
    QCOMPARE(other.topoMap().label(1), std::string("n2"));
    QCOMPARE(other.topoMap().label(2), std::string("lift"));
    QCOMPARE(other.view()->nodeItems()[2]->label(), QStringLiteral("lift · Y3"));
    QCOMPARE(other.view()->branchItems().size(), size_t(3));
    QCOMPARE(other.view()->stubItems().size(), size_t(1));
    // The file is the core's format, names and all.
    std::string id;
    const TopoMap read = parseTopoMap(readOrderedJsonFile(path.toStdString()), "test", id);
    QCOMPARE(read.nodes[0].name, std::string("lab"));
    QCOMPARE(read.branches[2].length, 15.0);
}

void TopoMapViewTest::aMalformedFileLeavesTheMapUnchanged() {
    ProjectDocument doc;
    TopoMapDock dock(&doc);
    dock.showTopoMap(sampleTopoMap(), QStringLiteral("loop"), QStringLiteral("test"));
    QVERIFY(dock.renameNode(0, QStringLiteral("lab")));
    // A port naming a branch that does not exist.
    auto j = topoMapToJson(sampleTopoMap(), "other");
    j["nodes"][1]["ports"][0] = 9;
    const QString bad = dir_.filePath(QStringLiteral("bad.json"));
    writeJsonFileAtomic(bad.toStdString(), j);
    const QString garbage = dir_.filePath(QStringLiteral("garbage.json"));
    {
        QFile f(garbage);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": \"waymark-topo-map\",");
    }
    QSignalSpy messages(&dock, &TopoMapDock::message);
    for (const QString& path : {bad, garbage}) {
        QVERIFY(!dock.openTopoMap(path));
        QCOMPARE(dock.mapId(), QStringLiteral("loop"));
        QCOMPARE(dock.topoMap().label(0), std::string("lab"));
        QCOMPARE(dock.view()->nodeItems().size(), size_t(3));
        QCOMPARE(dock.undoStack()->count(), 2);
    }
    QCOMPARE(messages.size(), 2);
    QVERIFY(messages[0][1].toBool());
    // The message names the file and the field.
    QVERIFY(messages[0][0].toString().contains(QStringLiteral("bad.json")));
    QVERIFY(messages[0][0].toString().contains(QStringLiteral("ports")));
    QVERIFY(messages[1][0].toString().contains(QStringLiteral("garbage.json")));
}

void TopoMapViewTest::aPickedPlaceIsSentWithTheRobotsLabels() {
    ProjectDocument doc;
    TopoMapDock dock(&doc);
    dock.resize(800, 700);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    dock.showTopoMap(sampleTopoMap(), QStringLiteral("loop"), QStringLiteral("robot"));
    dock.view()->fitToContent();
    // Named here: the robot still knows it as n1.
    QVERIFY(dock.renameNode(0, QStringLiteral("lab")));
    QVERIFY(!dock.sendButton()->isEnabled());
    QSignalSpy requests(&dock, &TopoMapDock::destinationRequested);
    QTest::mouseClick(dock.view()->viewport(), Qt::LeftButton, {},
                      viewportPoint(*dock.view(), 3.0, 0));
    QVERIFY(dock.destination().has_value());
    QVERIFY(dock.view()->destinationItem()->isVisible());
    QVERIFY(dock.sendButton()->isEnabled());
    QCOMPARE(requests.size(), 0); // a click picks, the button sends
    QTest::mouseClick(dock.sendButton(), Qt::LeftButton);
    QCOMPARE(requests.size(), 1);
    QCOMPARE(requests[0][0].toString(), QStringLiteral("loop"));
    QCOMPARE(requests[0][1].toString(), QStringLiteral("n1"));
    QCOMPARE(requests[0][2].toString(), QStringLiteral("n2"));
    QVERIFY(std::abs(requests[0][3].toDouble() - 3.0) < 2.0 / dock.view()->pixelsPerMetre());
}

void TopoMapViewTest::theProjectFileKeepsTheMapItsNamesAndTheRobotsLabels() {
    ProjectDocument doc;
    TopoMapDock dock(&doc);
    dock.showTopoMap(sampleTopoMap(), QStringLiteral("loop"), QStringLiteral("robot"));
    QVERIFY(dock.renameNode(0, QStringLiteral("lab")));
    const QString project = dir_.filePath(QStringLiteral("topo.waymark"));
    QString error;
    QVERIFY2(doc.save(project, &error), qPrintable(error));
    QVERIFY(!doc.isModified());

    ProjectDocument reopened;
    TopoMapDock other(&reopened);
    QVERIFY2(reopened.open(project, &error), qPrintable(error));
    QVERIFY(other.hasMap());
    QCOMPARE(other.mapId(), QStringLiteral("loop"));
    QCOMPARE(other.topoMap().label(0), std::string("lab"));
    QCOMPARE(other.view()->nodeItems()[0]->label(), QStringLiteral("lab · Y6"));
    QCOMPARE(other.view()->branchItems().size(), size_t(3));
    // The robot still knows node 0 as n1: the project kept the labels it was learned with.
    QCOMPARE(reopened.topoMap()->robot_labels, (std::vector<std::string>{"n1", "n2", "n3"}));
    QVERIFY(!reopened.isModified());

    // A project whose robot labels do not match its map is refused whole, naming the field.
    auto j = readOrderedJsonFile(project.toStdString());
    j["topo_robot_labels"] = {"n1"};
    const QString bad = dir_.filePath(QStringLiteral("bad-labels.waymark"));
    writeJsonFileAtomic(bad.toStdString(), j);
    QVERIFY(!reopened.open(bad, &error));
    QVERIFY2(error.contains(QStringLiteral("topo_robot_labels")), qPrintable(error));
    QCOMPARE(other.topoMap().label(0), std::string("lab")); // the open project is unchanged
}

void TopoMapViewTest::beliefBarsAreSortedLargestFirst() {
    TopoBeliefBars bars;
    bars.setBeliefs({{"a", 0.1}, {"b", 0.7}, {"c", 1.5}, {"d", -1}});
    QCOMPARE(bars.beliefs().size(), size_t(4));
    QCOMPARE(bars.beliefs()[0].first, QStringLiteral("c"));
    QCOMPARE(bars.beliefs()[0].second, 1.0); // clamped
    QCOMPARE(bars.beliefs()[1].first, QStringLiteral("b"));
    QCOMPARE(bars.beliefs()[3].second, 0.0);
    bars.resize(300, bars.sizeHint().height());
    QImage image(bars.size(), QImage::Format_ARGB32);
    bars.render(&image); // paints without a crash, also with more than kMaxBars
    std::vector<std::pair<QString, double>> many;
    for (int i = 0; i < 12; ++i)
        many.emplace_back(QString::number(i), i / 12.0);
    bars.setBeliefs(many);
    QCOMPARE(bars.beliefs()[0].first, QStringLiteral("11"));
    QVERIFY(bars.sizeHint().height() > 8 * bars.fontMetrics().height());

    // The dock labels states "from→toward".
    ProjectDocument doc;
    TopoMapDock dock(&doc);
    dock.showTopoMap(sampleTopoMap(), QStringLiteral("loop"), QStringLiteral("test"));
    dock.setBeliefs({{TopoState{0, 1}, 0.25}, {TopoState{1, 0}, 0.75}, {TopoState{3, 1}, 0.0}});
    const auto& shown = dock.beliefBars()->beliefs();
    QCOMPARE(shown.size(), size_t(3));
    QCOMPARE(shown[0].first, QStringLiteral("n3→n2"));
    QCOMPARE(shown[1].first, QStringLiteral("n1→n2"));
    QCOMPARE(shown[2].first, QStringLiteral("n3→?"));
}

void TopoMapViewTest::theMainWindowOffersTheTopologicalMap() {
    MainWindow w;
    QVERIFY(w.topoMapDock());
    QVERIFY(w.findChild<QAction*>(QStringLiteral("openTopoMapAction")));
    QVERIFY(w.findChild<QAction*>(QStringLiteral("saveTopoMapAction")));
    const QString path = dir_.filePath(QStringLiteral("window.json"));
    writeJsonFileAtomic(path.toStdString(), topoMapToJson(sampleTopoMap(), "loop"));
    QVERIFY(w.topoMapDock()->openTopoMap(path));
    QCOMPARE(w.topoMapDock()->view()->nodeItems().size(), size_t(3));
    QVERIFY(w.topoMapDock()->windowTitle().contains(QStringLiteral("window.json")));
}

QTEST_MAIN(TopoMapViewTest)
#include "topo_map_view_test.moc"
