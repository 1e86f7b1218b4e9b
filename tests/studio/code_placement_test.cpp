// File → Plan code placement: a world's coverage heat map, Plan, dragging a code along a wall,
// adding and deleting codes, undo and redo, saving the world; real widgets, clicked with QTest.
#include "test_support.hpp"

#include "code_placement_window.hpp"
#include "coverage_scene.hpp"
#include "main_window.hpp"
#include "map_view.hpp"

#include "base/json_file.hpp"

#include <QAction>
#include <QGraphicsPixmapItem>
#include <QLabel>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace waymark;
using namespace waymark::studio;

namespace {

const QString kTwoRooms =
    QStringLiteral(WAYMARK_SOURCE_DIR "/resources/worlds/two-rooms.world.json");

QPoint viewPoint(const CodePlacementWindow& w, const Eigen::Vector2d& p) {
    return w.view()->mapFromScene(QPointF(p.x(), p.y()));
}

// Opens the two-rooms sample in `w`, shown and fitted, so that view points map to the building.
bool showTwoRooms(CodePlacementWindow& w) {
    if (!w.openWorld(kTwoRooms))
        return false;
    w.resize(1200, 500);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w))
        return false;
    w.view()->fitToContent();
    QCoreApplication::processEvents();
    return true;
}

int uncovered(const widgets::CoverageScene& scene) {
    return int(std::count(scene.counts().begin(), scene.counts().end(), 0));
}

} // namespace

class CodePlacementTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test_support::isolateSettings(); }
    void theMenuOpensTheWindow();
    void aWorldShowsItsCoverage();
    void planCoversEveryPlaceAndUndoes();
    void draggingACodeAlongAWallChangesTheCoverage();
    void addAndDeleteCodes();
    void saveWritesTheLayout();
    void aBadWorldChangesNothing();
};

void CodePlacementTest::theMenuOpensTheWindow() {
    MainWindow main;
    main.show();
    QVERIFY(QTest::qWaitForWindowExposed(&main));
    QAction* act = main.findChild<QAction*>(QStringLiteral("codePlacementAction"));
    QVERIFY(act);
    act->trigger();
    auto* w = main.findChild<CodePlacementWindow*>();
    QVERIFY(w);
    QVERIFY(w->isVisible());
    QVERIFY(w->isWindow());
    QCOMPARE(main.showCodePlacement(kTwoRooms), w); // one window, now with a world
    QCOMPARE(int(w->layout().codes.size()), 16);
}

void CodePlacementTest::aWorldShowsItsCoverage() {
    CodePlacementWindow w;
    QVERIFY(!w.planAction()->isEnabled());
    QVERIFY(w.openWorld(kTwoRooms));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const auto& scene = *w.scene();
    QCOMPARE(int(scene.places().size()), 595);
    QCOMPARE(int(scene.codeItems().size()), 16);
    QCOMPARE(scene.codeItems()[0]->label(), QStringLiteral("A01"));
    // The sample's own layout: 87.4 % (`waymark-cli markers coverage` says the same).
    QVERIFY(std::abs(scene.coverage() - 520.0 / 595.0) < 1e-9);
    QVERIFY(w.coverageLabel()->text().contains(QStringLiteral("87.4 %")));
    QVERIFY(w.coverageLabel()->text().contains(QStringLiteral("16 codes")));
    // One heat map cell per place: the pixmap spans the places' grid.
    const QPixmap heat = scene.heatItem()->pixmap();
    QCOMPARE(heat.width(), 62);
    QCOMPARE(heat.height(), 10);
    // Red where no code is read, green where one is.
    const QImage img = heat.toImage();
    bool red = false, green = false;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const QColor c = img.pixelColor(x, y);
            red |= c.alpha() > 0 && c.red() > c.green() + 80;
            green |= c.alpha() > 0 && c.green() > c.red() + 40;
        }
    QVERIFY(red && green);
    QVERIFY(w.planAction()->isEnabled());
}

void CodePlacementTest::planCoversEveryPlaceAndUndoes() {
    CodePlacementWindow w;
    QVERIFY(w.openWorld(kTwoRooms));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const double before = w.scene()->coverage();
    w.planAction()->trigger();
    QCOMPARE(w.scene()->coverage(), 1.0);
    const int planned = int(w.layout().codes.size());
    QVERIFY(planned > 16);
    QCOMPARE(w.layout().labels.front(), QStringLiteral("A01"));
    QVERIFY(w.coverageLabel()->text().contains(QStringLiteral("100.0 %")));
    QCOMPARE(w.undoStack()->undoText(), QStringLiteral("Plan %1 code(s)").arg(planned));
    w.undoStack()->undo();
    QCOMPARE(int(w.layout().codes.size()), 16);
    QCOMPARE(w.scene()->coverage(), before);
    w.undoStack()->redo();
    QCOMPARE(int(w.layout().codes.size()), planned);
    // Two codes per place: more codes, every place reads two.
    w.kSpin()->setValue(2);
    QVERIFY(w.scene()->coverage() < 1.0);
    w.planAction()->trigger();
    QCOMPARE(w.scene()->coverage(), 1.0);
    QVERIFY(int(w.layout().codes.size()) > planned);
    for (int n : w.scene()->counts())
        QVERIFY(n >= 2);
    // A cap on the codes: at most that many.
    w.kSpin()->setValue(1);
    w.maxCodesSpin()->setValue(4);
    w.planAction()->trigger();
    QCOMPARE(int(w.layout().codes.size()), 4);
    QVERIFY(w.scene()->coverage() < 1.0);
}

void CodePlacementTest::draggingACodeAlongAWallChangesTheCoverage() {
    CodePlacementWindow w;
    QVERIFY(showTwoRooms(w));
    // B07 on the east wall (16, 1.5), facing west: drag it to the south-east corner region.
    int index = -1;
    for (size_t i = 0; i < w.layout().labels.size(); ++i)
        if (w.layout().labels[i] == QLatin1String("B07"))
            index = int(i);
    QVERIFY(index >= 0);
    const PlacedCode from = w.layout().codes[size_t(index)];
    const int uncoveredBefore = uncovered(*w.scene());
    QWidget* vp = w.view()->viewport();
    const QPoint press = viewPoint(w, from.position + Eigen::Vector2d(-0.1, 0));
    QTest::mousePress(vp, Qt::LeftButton, {}, press);
    // Toward the bottom wall: it must stay on a wall all the way.
    const Eigen::Vector2d target(15.5, 0.15);
    for (int step = 1; step <= 8; ++step) {
        const Eigen::Vector2d p = from.position + (target - from.position) * (step / 8.0);
        QTest::mouseMove(vp, viewPoint(w, p));
    }
    // While dragging the heat map already shows the layout with the code where it is now;
    // nothing is an edit yet.
    QCOMPARE(w.undoStack()->count(), 0);
    std::vector<PlacedCode> trial = w.layout().codes;
    trial[size_t(index)] = w.scene()->codeItems()[size_t(index)]->code();
    QVERIFY((trial[size_t(index)].position - from.position).norm() > 1.0);
    QCOMPARE(w.scene()->counts(), coverageCounts(w.scene()->walls(), w.scene()->places(), trial,
                                                 visibilityForCodeSize(0.08)));
    QTest::mouseRelease(vp, Qt::LeftButton, {}, viewPoint(w, target));
    QTRY_COMPARE(w.undoStack()->count(), 1);
    QCOMPARE(w.undoStack()->undoText(), QStringLiteral("Move code B07"));
    const PlacedCode to = w.layout().codes[size_t(index)];
    // Snapped to the bottom wall (y = 0) facing north, near the pointer.
    QVERIFY(std::abs(to.position.y()) < 1e-9);
    QVERIFY(std::abs(to.yaw - kPi / 2) < 1e-9);
    // The item keeps the pointer's offset from where it was grabbed (0.1 m east).
    QVERIFY2(std::abs(to.position.x() - 15.6) < 0.1, qPrintable(QString::number(to.position.x())));
    QVERIFY(uncovered(*w.scene()) != uncoveredBefore);
    QCOMPARE(w.scene()->counts(), coverageCounts(w.scene()->walls(), w.scene()->places(),
                                                 w.layout().codes, visibilityForCodeSize(0.08)));
    w.undoStack()->undo();
    QVERIFY((w.layout().codes[size_t(index)].position - from.position).norm() < 1e-12);
    QCOMPARE(uncovered(*w.scene()), uncoveredBefore);
}

void CodePlacementTest::addAndDeleteCodes() {
    CodePlacementWindow w;
    QVERIFY(showTwoRooms(w));
    QWidget* vp = w.view()->viewport();
    // A double click near the top wall of the reception adds a code there, facing south.
    const int before = uncovered(*w.scene());
    QTest::mouseDClick(vp, Qt::LeftButton, {}, viewPoint(w, {10.0, 2.8}));
    QTRY_COMPARE(int(w.layout().codes.size()), 17);
    const PlacedCode added = w.layout().codes.back();
    QVERIFY(std::abs(added.position.y() - 3.0) < 1e-9);
    QVERIFY(std::abs(added.yaw + kPi / 2) < 1e-9);
    QCOMPARE(w.layout().labels.back(), QStringLiteral("A09")); // A01..A08 are taken
    QVERIFY(uncovered(*w.scene()) < before);
    // A double click in the middle of a room (far from any wall) adds nothing.
    QTest::mouseDClick(vp, Qt::LeftButton, {}, viewPoint(w, {3.0, 1.5}));
    QCOMPARE(int(w.layout().codes.size()), 17);
    // Select it and press Delete: removed, one undo step.
    w.scene()->codeItems().back()->setSelected(true);
    w.view()->setFocus();
    QTest::keyClick(vp, Qt::Key_Delete);
    QTRY_COMPARE(int(w.layout().codes.size()), 16);
    QCOMPARE(w.undoStack()->undoText(), QStringLiteral("Remove A09"));
    QCOMPARE(uncovered(*w.scene()), before);
    w.undoStack()->undo();
    QCOMPARE(int(w.layout().codes.size()), 17);
}

void CodePlacementTest::saveWritesTheLayout() {
    CodePlacementWindow w;
    QVERIFY(w.openWorld(kTwoRooms));
    w.planAction()->trigger();
    w.sizeSpin()->setValue(0.1);
    w.sizeSpin()->setValue(0.12); // one undo step for both
    QCOMPARE(w.undoStack()->count(), 2);
    QCOMPARE(w.scene()->coverage(), 1.0); // larger codes read from farther
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("planned.world.json"));
    QVERIFY(w.saveWorld(path));
    QVERIFY(w.undoStack()->isClean());
    const World saved = loadWorld(path.toStdString());
    QCOMPARE(saved.codes.size(), w.layout().codes.size());
    QCOMPARE(saved.walls.size(), size_t(4));
    for (size_t i = 0; i < saved.codes.size(); ++i) {
        QCOMPARE(QString::fromStdString(saved.codes[i].label), w.layout().labels[i]);
        QCOMPARE(saved.codes[i].size, 0.12);
        QCOMPARE(saved.codes[i].x, w.layout().codes[i].position.x());
    }
    w.undoStack()->undo(); // the size, back to 8 cm
    QCOMPARE(w.sizeSpin()->value(), 0.08);
    QVERIFY(!w.undoStack()->isClean());
    // An unwritable place: an error, the file elsewhere untouched.
    QVERIFY(!w.saveWorld(dir.filePath(QStringLiteral("no-such-dir/x.world.json"))));
    QVERIFY(w.lastError().contains(QStringLiteral("Cannot save")));
}

void CodePlacementTest::aBadWorldChangesNothing() {
    CodePlacementWindow w;
    QVERIFY(w.openWorld(kTwoRooms));
    w.planAction()->trigger();
    const int codes = int(w.layout().codes.size());
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.world.json"));
    writeFileAtomic(bad.toStdString(), "{\"format\": \"waymark-world\", \"version\": 1,");
    QVERIFY(!w.openWorld(bad));
    QVERIFY(w.lastError().contains(QStringLiteral("Cannot open")));
    QCOMPARE(int(w.layout().codes.size()), codes);
    QCOMPARE(w.undoStack()->count(), 1);
    QCOMPARE(int(w.scene()->places().size()), 595);
}

QTEST_MAIN(CodePlacementTest)
#include "code_placement_test.moc"
