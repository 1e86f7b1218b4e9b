// The topological demo end to end in the studio: `--demo-scenario topo-loop` starts the simulated
// robot, which explores on its own; the map it learned appears in the topological dock; a click
// on a branch and "Send the robot here" upload, verify and start a mission that ends done, the
// robot's arrow shown on the map meanwhile.
#include "test_support.hpp"

#include "main_window.hpp"
#include "robot_link.hpp"
#include "topo_map_dock.hpp"

#include "topo_map_items.hpp"
#include "topo_map_view.hpp"

#include "protocol/messages.hpp"

#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include <optional>

using namespace waymark;
using namespace waymark::studio;

class TopoDemoTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test_support::isolateSettings(); }
    void theRobotExploresAndGoesWhereTheBranchWasClicked();
};

void TopoDemoTest::theRobotExploresAndGoesWhereTheBranchWasClicked() {
    MainWindow window;
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy missions(window.link(), &RobotLink::missionEventReceived);
    window.startDemo(
        50, QStringLiteral(WAYMARK_SOURCE_DIR "/resources/scenarios/topo-loop.scenario.json"));
    TopoMapDock* dock = window.topoMapDock();
    QTRY_VERIFY_WITH_TIMEOUT(dock->hasMap(), 300000);
    QCOMPARE(dock->topoMap().nodes.size(), size_t(6)); // the loop's junctions, corner, dead ends
    QVERIFY(dock->isVisible());

    // Click the middle of the first branch drawn.
    dock->view()->fitToContent();
    const widgets::TopoBranchItem* branch = nullptr;
    for (QGraphicsItem* item : dock->view()->scene()->items())
        if (auto* b = dynamic_cast<const widgets::TopoBranchItem*>(item))
            branch = b;
    QVERIFY(branch);
    const QPointF mid = branch->mapToScene(branch->path().pointAtPercent(0.5));
    QTest::mouseClick(dock->view()->viewport(), Qt::LeftButton, {},
                      dock->view()->mapFromScene(mid));
    QVERIFY(dock->destination().has_value());
    QTRY_VERIFY_WITH_TIMEOUT(dock->sendButton()->isEnabled(), 10000);
    QTest::mouseClick(dock->sendButton(), Qt::LeftButton);

    // Verified, started, driven, done; the arrow was on the map on the way.
    std::optional<protocol::MissionState> end;
    auto ended = [&] {
        for (const auto& args : missions) {
            const auto e = args.at(0).value<protocol::MissionEvent>();
            if (e.state == protocol::MissionState::Done ||
                e.state == protocol::MissionState::Failed ||
                e.state == protocol::MissionState::Aborted) {
                end = e.state;
                return true;
            }
        }
        return false;
    };
    bool arrowSeen = false;
    QTRY_VERIFY_WITH_TIMEOUT(
        (arrowSeen = arrowSeen || dock->view()->robotItem()->isVisible(), ended()), 300000);
    QVERIFY(arrowSeen);
    QCOMPARE(int(*end), int(protocol::MissionState::Done));
}

QTEST_MAIN(TopoDemoTest)
#include "topo_demo_test.moc"
