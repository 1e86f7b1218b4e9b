// The robot map grows in the studio while the robot learns: the demo's simulated robot drives
// its tour, and before learning ends the robot-map view already holds a record for every light
// the robot announced (event.learn "light"), where it announced it; the map learned at the end
// has those records, under the same ids, near there.
#include "test_support.hpp"

#include "live_learning.hpp"
#include "main_window.hpp"
#include "project_document.hpp"
#include "robot_link.hpp"
#include "robot_map_dock.hpp"

#include "lights_layer_item.hpp"
#include "map_scenes.hpp"

#include "protocol/messages.hpp"

#include <QDockWidget>
#include <QSignalSpy>
#include <QTest>

#include <map>

using namespace waymark;
using namespace waymark::studio;

class LiveLearningTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test_support::isolateSettings(); }
    void theRobotMapGrowsWhileTheRobotLearns();
};

void LiveLearningTest::theRobotMapGrowsWhileTheRobotLearns() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy learn(window.link(), &RobotLink::learnEventReceived);
    window.startDemo(50);
    std::map<std::string, Eigen::Vector2d> announced;
    auto collect = [&] {
        announced.clear();
        for (const auto& args : learn) {
            const auto e = args.at(0).value<protocol::LearnEvent>();
            if (e.state == "light")
                announced[e.details.at("id").get<std::string>()] = {
                    e.details.at("x").get<double>(), e.details.at("y").get<double>()};
        }
        return announced.size();
    };
    QTRY_VERIFY_WITH_TIMEOUT(collect() >= 5, 180000);
    // Learning still runs: no learned map yet, and the view holds exactly the records announced.
    QVERIFY(window.liveLearning()->active());
    QVERIFY(window.document()->robotMap() == nullptr);
    const widgets::LightsLayerItem* lights = window.robotMapDock()->scene()->lights();
    QVERIFY(lights);
    QCOMPARE(lights->lightCount(), announced.size());
    for (const auto& l : window.liveLearning()->map().lights) {
        QVERIFY2(announced.count(l.id), l.id.c_str());
        QVERIFY((announced.at(l.id) - l.pose.t).norm() < 1e-9);
    }
    QVERIFY(window.robotMapDock()->windowTitle().contains(QString::number(announced.size())));
    QVERIFY(window.liveLearning()->map().trajectory.size() >= 2); // the path driven so far

    // The learned map keeps each announced record, near where it was announced.
    const auto early = announced;
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->robotMap() != nullptr, 180000);
    const RobotMap& map = *window.document()->robotMap();
    for (const auto& [id, at] : early) {
        const RobotMapLight* rec = map.findLight(id);
        QVERIFY2(rec, id.c_str());
        QVERIFY2((rec->pose.t - at).norm() < 1.5, id.c_str());
    }
    QVERIFY(window.document()->userMap() != nullptr); // and the user map appears
    QCOMPARE(window.robotMapDock()->scene()->lights()->lightCount(), map.lights.size());
}

QTEST_MAIN(LiveLearningTest)
#include "live_learning_test.moc"
