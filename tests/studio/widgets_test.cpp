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

#include <algorithm>
#include <cmath>
#include <optional>

using namespace waymark;
using namespace waymark::widgets;

class WidgetsTest : public QObject {
    Q_OBJECT
  private slots:
    void trajectoryDecimatesToThePixelGrid();
    void trajectoryOfAMillionPointsRenders();
    void lightsLayerCullsToTheShownArea();
    void lightsLayerDrawsOnlyFromHalfAPixelPerMetre();
    void declutterKeepsByPriorityThenIndex();
    void lightsLayerDrawsLabelsThatDoNotOverlap();
    void lightsLayerDeclutterIsTheSameInAPartialRepaint();
    void lightsLayerDrawsHighlightedLightsOnTop();
    void lightsLayerFindsTheNearestLightWithinARadius();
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
// A row of lights every `step` metres along x, labelled l0, l1, ...
std::vector<LightMark> lightRow(int n, double step = 5.0) {
    std::vector<LightMark> marks;
    for (int i = 0; i < n; ++i)
        marks.push_back(
            {QPointF(step * i, 0.0), 0.0, palette::kLight, QStringLiteral("l%1").arg(i)});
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

void WidgetsTest::declutterKeepsByPriorityThenIndex() {
    // Three boxes in a chain (each overlaps its neighbours, the outer two do not meet) and a
    // fourth clear of them.
    const std::vector<QRectF> rects{QRectF(0, 0, 10, 10), QRectF(6, 2, 10, 10),
                                    QRectF(12, 0, 10, 10), QRectF(40, 0, 10, 10)};
    using V = std::vector<size_t>;
    // By index: the first, then the third (clear of the first), and the fourth.
    QCOMPARE(LightsLayerItem::declutterLabels(rects, {}), V({0, 2, 3}));
    // The middle one first: it alone of the three, with the clear one.
    QCOMPARE(LightsLayerItem::declutterLabels(rects, {0, 1, 0, 0}), V({1, 3}));
    // Those from `alwaysFrom` are kept whatever they overlap, and block the others.
    QCOMPARE(LightsLayerItem::declutterLabels(rects, {0, 2, 2, 0}, 2), V({1, 2, 3}));
    // Rectangles that only touch do not overlap.
    QCOMPARE(LightsLayerItem::declutterLabels({QRectF(0, 0, 10, 10), QRectF(10, 0, 10, 10)}, {}),
             V({0, 1}));
    QVERIFY(LightsLayerItem::declutterLabels({}, {}).empty());
}

namespace {
// Renders `scene`'s `source` rectangle onto a white image at `ppm` pixels per metre.
QImage renderAt(QGraphicsScene& scene, const QRectF& source, double ppm) {
    QImage image(static_cast<int>(source.width() * ppm), static_cast<int>(source.height() * ppm),
                 QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    scene.render(&p, QRectF(image.rect()), source);
    return image;
}

// A row of `n` lights a metre apart whose second one has a crossing tag.
std::vector<LightMark> crowdedRow(int n = 30) {
    auto marks = lightRow(n, 1.0);
    marks[1].label = QStringLiteral("u1 [D]");
    return marks;
}

bool contains(const std::vector<size_t>& v, size_t i) {
    return std::find(v.begin(), v.end(), i) != v.end();
}
} // namespace

void WidgetsTest::lightsLayerDrawsLabelsThatDoNotOverlap() {
    QGraphicsScene scene;
    auto* layer = new LightsLayerItem(crowdedRow());
    scene.addItem(layer);
    // 8 px/m: labels of some 15 px, lights 8 px apart.
    renderAt(scene, QRectF(-2, -6, 36, 12), 8.0);
    const auto& drawn = layer->lastDrawnLabels();
    const auto& rects = layer->lastDrawnLabelRects();
    QCOMPARE(rects.size(), drawn.size());
    QVERIFY(drawn.size() > 3);
    QVERIFY(drawn.size() < layer->lightCount());
    for (size_t a = 0; a < rects.size(); ++a) {
        QVERIFY(!rects[a].isEmpty());
        for (size_t b = a + 1; b < rects.size(); ++b)
            QVERIFY2(!rects[a].intersects(rects[b]),
                     qPrintable(QStringLiteral("l%1 and l%2").arg(drawn[a]).arg(drawn[b])));
    }
    // The crossing label wins over its plain neighbour, drawn first by index otherwise.
    QVERIFY(contains(drawn, 1));
    QVERIFY(!contains(drawn, 0));
    // Below kLabelZoom no label at all.
    renderAt(scene, QRectF(-2, -6, 36, 12), 0.8 * widgets::LightsLayerItem::kLabelZoom);
    QVERIFY(layer->lastDrawnLabels().empty());
}

void WidgetsTest::lightsLayerDeclutterIsTheSameInAPartialRepaint() {
    QGraphicsScene scene;
    auto* layer = new LightsLayerItem(crowdedRow(100));
    scene.addItem(layer);
    renderAt(scene, QRectF(-2, -6, 104, 12), 8.0);
    const std::vector<size_t> full = layer->lastDrawnLabels();
    // Strips of the same zoom, as a pan or a moving marker repaints: the labels they draw are
    // those the full frame drew, not a fresh choice among the lights near each strip.
    for (int k = 0; k < 10; ++k) {
        renderAt(scene, QRectF(40.0 + 1.7 * k, -6, 4, 12), 8.0);
        const auto& strip = layer->lastDrawnLabels();
        QVERIFY(!strip.empty());
        for (size_t i : strip)
            QVERIFY2(contains(full, i), qPrintable(QStringLiteral("strip %1: l%2").arg(k).arg(i)));
    }
}

void WidgetsTest::lightsLayerDrawsHighlightedLightsOnTop() {
    QGraphicsScene scene;
    auto* layer = new LightsLayerItem(crowdedRow());
    scene.addItem(layer);
    QVERIFY(layer->highlighted().empty());
    // Out of range and repeated indices are dropped.
    layer->setHighlighted({3, 99, 3, 2});
    QCOMPARE(layer->highlighted(), std::vector<size_t>({3, 2}));
    layer->setHighlighted({2});
    QCOMPARE(layer->highlighted(), std::vector<size_t>({2}));
    // Source (-2, -6) at 8 px/m: light i at pixel ((i + 2) * 8, 48).
    const QImage image = renderAt(scene, QRectF(-2, -6, 36, 12), 8.0);
    QCOMPARE(image.pixelColor(4 * 8, 48), LightsLayerItem::kHighlight);
    QCOMPARE(image.pixelColor(8 * 8, 48), palette::kLight);
    // Its halo: a tint of the highlight colour around the bar (below it, clear of labels).
    const QColor halo = image.pixelColor(4 * 8, 48 + 9);
    QVERIFY2(halo != QColor(Qt::white) && halo.red() > halo.blue() + 20, qPrintable(halo.name()));
    // Its label is drawn, over the crossing label it overlaps.
    const auto& drawn = layer->lastDrawnLabels();
    QVERIFY(contains(drawn, 2));
    QVERIFY(!contains(drawn, 1));
    layer->setHighlighted({});
    QVERIFY(layer->highlighted().empty());
    QCOMPARE(renderAt(scene, QRectF(-2, -6, 36, 12), 8.0).pixelColor(4 * 8, 48), palette::kLight);
}

void WidgetsTest::lightsLayerFindsTheNearestLightWithinARadius() {
    QGraphicsScene scene;
    auto* layer = new LightsLayerItem(lightRow(20)); // every 5 m
    scene.addItem(layer);
    layer->setPos(100, 0); // lightAt takes scene coordinates
    QCOMPARE(layer->lightAt(QPointF(110.4, 0.3), 1.0), std::optional<size_t>(2));
    QCOMPARE(layer->lightAt(QPointF(112.4, 0.0), 1.0), std::nullopt); // 2.4 m and 2.6 m off
    QCOMPARE(layer->lightAt(QPointF(112.4, 0.0), 3.0), std::optional<size_t>(2));
    QCOMPARE(layer->lightAt(QPointF(112.6, 0.0), 3.0), std::optional<size_t>(3));
    // Across a culling cell's edge (kCell = 40 m): light 8 is in the next cell.
    QCOMPARE(layer->lightAt(QPointF(139.7, 0.0), 0.5), std::optional<size_t>(8));
    // The radius is inclusive; halfway between two the lower index.
    QCOMPARE(layer->lightAt(QPointF(100.0, 10.0), 9.99), std::nullopt);
    QCOMPARE(layer->lightAt(QPointF(100.0, 10.0), 10.0), std::optional<size_t>(0));
    QCOMPARE(layer->lightAt(QPointF(102.5, 0.0), 3.0), std::optional<size_t>(0));
    QCOMPARE(layer->lightAt(QPointF(110.0, 0.0), -1.0), std::nullopt);
    QCOMPARE(LightsLayerItem({}).lightAt(QPointF(0, 0), 100.0), std::nullopt);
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
