// Focused tests of waymark_widgets: trajectory level of detail, the map view's zoom, the route
// and mission models.
#include "lights_layer_item.hpp"
#include "local_view_widget.hpp"
#include "map_items.hpp"
#include "map_scenes.hpp"
#include "map_view.hpp"
#include "route_models.hpp"
#include "trajectory_item.hpp"

#include <QApplication>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include <cmath>

using namespace waymark;
using namespace waymark::widgets;

class WidgetsTest : public QObject {
    Q_OBJECT
  private slots:
    void trajectoryDecimatesToThePixelGrid();
    void trajectoryOfAMillionPointsRenders();
    void lightsLayerCullsToTheShownArea();
    void lightsLayerDrawsOnlyFromHalfAPixelPerMetre();
    void wheelZoomKeepsThePointUnderTheCursor();
    void fitToContentShowsEverything();
    void routeModelRequestsOffsetEdits();
    void missionModelListsSegmentsAndJumps();
};

namespace {
std::vector<QPointF> spiral(size_t n) {
    std::vector<QPointF> pts;
    pts.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        const double a = 0.0001 * static_cast<double>(i);
        pts.emplace_back((5 + a) * std::cos(a), (5 + a) * std::sin(a));
    }
    return pts;
}
} // namespace

void WidgetsTest::trajectoryDecimatesToThePixelGrid() {
    TrajectoryItem item(spiral(200000));
    const auto& coarse = item.decimated(1.0);
    const size_t coarseCount = coarse.size();
    const auto& fine = item.decimated(100.0);
    QVERIFY(coarseCount < fine.size());
    QVERIFY(fine.size() <= item.pointCount());
    // At 1 px/m, consecutive drawn points are at least half a pixel apart (but the last).
    const auto& again = item.decimated(1.0);
    QCOMPARE(again.size(), coarseCount);
    for (size_t i = 1; i + 1 < again.size(); ++i) {
        const QPointF d = again[i] - again[i - 1];
        QVERIFY(std::max(std::abs(d.x()), std::abs(d.y())) >= 0.25 - 1e-9);
    }
    QCOMPARE(again.front(), QPointF(5, 0));
}

void WidgetsTest::trajectoryOfAMillionPointsRenders() {
    QGraphicsScene scene;
    auto* item = new TrajectoryItem(spiral(1000000));
    scene.addItem(item);
    QImage image(400, 400, QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    scene.render(&painter, QRectF(0, 0, 400, 400), item->boundingRect());
    painter.end();
    // Drawn: some pixels are not white; and what was drawn is far fewer points than rows.
    int dark = 0;
    for (int y = 0; y < 400; y += 2)
        for (int x = 0; x < 400; x += 2)
            dark += image.pixelColor(x, y) != QColor(Qt::white);
    QVERIFY(dark > 100);
    const double ppm = 400.0 / item->boundingRect().width();
    QVERIFY(item->decimated(ppm).size() < 20000);
}

namespace {
// A row of lights every 5 m along x, labelled l0, l1, ...
std::vector<LightMark> lightRow(int n) {
    std::vector<LightMark> marks;
    for (int i = 0; i < n; ++i)
        marks.push_back(
            {QPointF(5.0 * i, 0.0), 0.0, palette::kLight, QStringLiteral("l%1").arg(i)});
    return marks;
}

// Returns the number of pixels of `image` that are not white.
int inkedPixels(const QImage& image) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            n += image.pixelColor(x, y) != QColor(Qt::white);
    return n;
}
} // namespace

void WidgetsTest::lightsLayerCullsToTheShownArea() {
    const LightsLayerItem layer(lightRow(2000)); // 10 km of corridor
    QCOMPARE(layer.lightCount(), size_t(2000));
    // A 20 m window around x = 5000 m: the lights within kReach of it, no others.
    const auto shown = layer.lightsIn(QRectF(4990, -5, 20, 10));
    QVERIFY(!shown.empty());
    for (size_t i : shown) {
        const double x = 5.0 * static_cast<double>(i);
        QVERIFY(x >= 4990 - LightsLayerItem::kReach && x <= 5010 + LightsLayerItem::kReach);
    }
    const double reach = LightsLayerItem::kReach;
    QCOMPARE(shown.size(), size_t(std::floor((20 + 2 * reach) / 5.0)) + 1);
    QVERIFY(layer.lightsIn(QRectF(0, 100, 10, 10)).empty()); // far off the row
}

void WidgetsTest::lightsLayerDrawsOnlyFromHalfAPixelPerMetre() {
    QGraphicsScene scene;
    scene.addItem(new LightsLayerItem(lightRow(40)));
    QImage image(200, 50, QImage::Format_ARGB32);
    // 200 px over 200 m: 1 px/m, the tubes are drawn.
    image.fill(Qt::white);
    {
        QPainter p(&image);
        scene.render(&p, QRectF(0, 0, 200, 50), QRectF(-5, -25, 200, 50));
    }
    QVERIFY(inkedPixels(image) > 40);
    // 200 px over 1000 m: 0.2 px/m, below kMinZoom: nothing.
    image.fill(Qt::white);
    {
        QPainter p(&image);
        scene.render(&p, QRectF(0, 0, 200, 50), QRectF(-400, -125, 1000, 250));
    }
    QCOMPARE(inkedPixels(image), 0);
}

void WidgetsTest::wheelZoomKeepsThePointUnderTheCursor() {
    QGraphicsScene scene(-500, -500, 1000, 1000);
    scene.addRect(-10, -10, 20, 20);
    MapView view;
    view.setScene(&scene);
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QPoint cursor(300, 80);
    const QPointF before = view.mapToScene(cursor);
    const double ppm = view.pixelsPerMetre();
    QWheelEvent wheel(QPointF(cursor), view.viewport()->mapToGlobal(QPointF(cursor)), QPoint(),
                      QPoint(0, 240), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view.viewport(), &wheel);
    QVERIFY(view.pixelsPerMetre() > ppm * 1.5);
    const QPointF after = view.mapToScene(cursor);
    QVERIFY2((after - before).manhattanLength() < 3.0 / view.pixelsPerMetre(),
             qPrintable(QStringLiteral("%1,%2 -> %3,%4")
                            .arg(before.x())
                            .arg(before.y())
                            .arg(after.x())
                            .arg(after.y())));
    // y is up: a point above the origin is drawn higher on screen.
    QVERIFY(view.mapFromScene(QPointF(0, 5)).y() < view.mapFromScene(QPointF(0, 0)).y());
}

void WidgetsTest::fitToContentShowsEverything() {
    QGraphicsScene scene(-1000, -1000, 2000, 2000);
    scene.addRect(100, 50, 40, 30);
    MapView view;
    view.setScene(&scene);
    view.resize(300, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.fitToContent();
    const QRectF visible = view.mapToScene(view.viewport()->rect()).boundingRect();
    QVERIFY(visible.contains(QRectF(100, 50, 40, 30)));
}

void WidgetsTest::routeModelRequestsOffsetEdits() {
    RouteTableModel model;
    Route route{
        "r", {Waypoint{"u1", std::string("l1"), {0.5, -0.25}}, Waypoint{"u2", std::nullopt, {}}}};
    model.setRoute(&route);
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.data(model.index(0, RouteTableModel::Light)).toString(), QStringLiteral("u1"));
    QCOMPARE(model.data(model.index(0, RouteTableModel::OffsetX), Qt::EditRole).toDouble(), 0.5);
    QVERIFY(model.flags(model.index(0, RouteTableModel::OffsetY)) & Qt::ItemIsEditable);
    QVERIFY(!(model.flags(model.index(0, RouteTableModel::Light)) & Qt::ItemIsEditable));
    QSignalSpy spy(&model, &RouteTableModel::offsetEditRequested);
    QVERIFY(model.setData(model.index(1, RouteTableModel::OffsetY), 2.0));
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).toInt(), 1);
    QCOMPARE(spy.at(0).at(1).toPointF(), QPointF(0, 2.0));
    // The model shows the route, not the request, until the owner applies it.
    QCOMPARE(model.data(model.index(1, RouteTableModel::OffsetY), Qt::EditRole).toDouble(), 0.0);
    QVERIFY(!model.setData(model.index(1, RouteTableModel::OffsetY), QStringLiteral("abc")));
    QCOMPARE(spy.count(), 1);
}

void WidgetsTest::missionModelListsSegmentsAndJumps() {
    Mission m;
    m.steps.push_back(SegmentStep{{0, 0}, {5, 0}, 1, {"l1", "l2"}});
    m.steps.push_back(JumpStep{"l2", "l9", 0.1});
    MissionStepsModel model;
    model.setMission(&m);
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.data(model.index(1, MissionStepsModel::From)).toString(), QStringLiteral("l2"));
    QCOMPARE(model.data(model.index(0, MissionStepsModel::Landmarks)).toString(),
             QStringLiteral("l1, l2"));
}

QTEST_MAIN(WidgetsTest)
#include "widgets_test.moc"
