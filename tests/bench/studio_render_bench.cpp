// StudioRender/1M: the robot map view (RobotMapScene in a MapView) with a 1,000,000-row
// trajectory rendered into an offscreen image at three zoom levels (whole map, 10x, 100x).
#include "map_scenes.hpp"
#include "map_view.hpp"
#include "trajectory_item.hpp"

#include <QGraphicsScene>

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <QPainter>

#include <cmath>
#include <memory>

namespace {

using namespace waymark;
using namespace waymark::widgets;

QApplication& app() {
    static int argc = 1;
    static char name[] = "waymark-bench";
    static char* argv[] = {name, nullptr};
    qputenv("QT_QPA_PLATFORM", "offscreen");
    static QApplication a(argc, argv);
    return a;
}

// A robot map of about 80 km: a meandering drive with a light every 5 m.
RobotMap bigMap() {
    RobotMap m;
    m.trajectory.reserve(1000000);
    Pose2 p;
    for (int i = 0; i < 1000000; ++i) {
        m.trajectory.push_back({0.25 * i, p});
        p = p * Pose2(0.08, 0.0, 0.002 * std::sin(i * 1e-4));
        if (i % 62 == 0)
            m.lights.push_back({"l" + std::to_string(m.lights.size() + 1), Pose2(p.t, 0.0),
                                static_cast<size_t>(i), std::nullopt, std::nullopt});
    }
    m.map_id = "bench";
    return m;
}

// Times rendering `scene` in a 1280x800 map view fitted to it, zoomed by 1, 10 or 100
// (state.range(0) = 0, 1, 2); returns the zoom.
double renderLoop(benchmark::State& state, QGraphicsScene& scene) {
    MapView view;
    view.setScene(&scene);
    view.resize(1280, 800);
    view.show(); // a hidden view defers fitting until shown
    QCoreApplication::processEvents();
    view.fitToContent();
    const double zoom[] = {1.0, 10.0, 100.0};
    view.scale(zoom[state.range(0)], zoom[state.range(0)]);
    QImage image(view.viewport()->size(), QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state) {
        QPainter painter(&image);
        view.render(&painter);
    }
    return zoom[state.range(0)];
}

void StudioRender(benchmark::State& state) {
    app();
    static const RobotMap map = bigMap();
    RobotMapScene scene;
    scene.setMaps(&map, nullptr);
    const double zoom = renderLoop(state, scene);
    state.SetLabel(std::to_string(map.trajectory.size()) + " rows, zoom x" +
                   std::to_string(static_cast<int>(zoom)));
}
BENCHMARK(StudioRender)
    ->Name("StudioRender/1M")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);

} // namespace

namespace {
// The trajectory item alone, to separate its cost from the lights'.
void TrajectoryOnly(benchmark::State& state) {
    app();
    static const RobotMap map = bigMap();
    std::vector<QPointF> pts;
    for (const auto& r : map.trajectory)
        pts.emplace_back(r.pose.x(), -r.pose.y());
    QGraphicsScene scene;
    scene.addItem(new TrajectoryItem(std::move(pts)));
    renderLoop(state, scene);
}
BENCHMARK(TrajectoryOnly)
    ->Name("StudioRender/TrajectoryOnly1M")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);
} // namespace
