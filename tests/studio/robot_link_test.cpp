// RobotLink against a real simulated robot: waymarkd --sim on a free loopback port (the path
// comes from $WAYMARKD, set by CTest). Waits are for socket events only, with generous limits.
#include "main_window.hpp"
#include "robot_link.hpp"
#include "test_support.hpp"

#include "sim_daemon.hpp"

#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace waymark;
using namespace waymark::protocol;
using namespace waymark::studio;

class RobotLinkTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void cleanupTestCase();
    void helloStatusAndTelemetry();
    void refusedRequestsReportTheirCode();
    void secondControllerIsBusy();
    void estopByClickAndByEsc();

  private:
    QProcess daemon_;
    QTemporaryDir dir_;
    quint16 port_ = 0;
};

void RobotLinkTest::initTestCase() {
    // A skipped robot-link test would pass unseen: without WAYMARKD it fails.
    QVERIFY2(!qEnvironmentVariable("WAYMARKD").isEmpty(), "WAYMARKD not set");
    port_ = test_support::startSimDaemon(
        daemon_, QStringLiteral(WAYMARK_SOURCE_DIR "/resources/scenarios/ladder.scenario.json"),
        dir_.filePath(QStringLiteral("port")));
    QVERIFY(port_ > 0);
}

void RobotLinkTest::cleanupTestCase() {
    test_support::stopSimDaemon(daemon_);
}

void RobotLinkTest::helloStatusAndTelemetry() {
    RobotLink link;
    QSignalSpy connected(&link, &RobotLink::connected);
    link.connectToRobot(QStringLiteral("127.0.0.1"), port_);
    QVERIFY(connected.wait(20000));
    QCOMPARE(link.state(), RobotLink::State::Connected);
    QVERIFY(link.isSimulation());

    std::optional<Reply> status;
    QVERIFY(link.send(StatusRequest{}, [&](const Reply& r) { status = r; }) > 0);
    QTRY_VERIFY_WITH_TIMEOUT(status.has_value(), 20000);
    QVERIFY(status->ok);
    QVERIFY(parseStatusReply(status->fields).state == RobotState::Idle);

    QSignalSpy telemetry(&link, &RobotLink::telemetryReceived);
    link.send(TelemetrySubscribe{20.0});
    QVERIFY(telemetry.wait(20000));
    const auto event = telemetry.at(0).at(0).value<TelemetryEvent>();
    QVERIFY(event.truth_pose.has_value());

    QSignalSpy gone(&link, &RobotLink::disconnected);
    link.disconnectFromRobot();
    QVERIFY(gone.count() == 1 || gone.wait(20000));
    QCOMPARE(link.state(), RobotLink::State::Disconnected);
    QCOMPARE(link.send(StatusRequest{}), qint64(-1));
}

void RobotLinkTest::refusedRequestsReportTheirCode() {
    RobotLink link;
    QSignalSpy connected(&link, &RobotLink::connected);
    link.connectToRobot(QStringLiteral("127.0.0.1"), port_);
    QVERIFY(connected.wait(20000));
    QSignalSpy failed(&link, &RobotLink::requestFailed);
    bool replied = false;
    link.send(MissionPause{}, [&](const Reply& r) { replied = !r.ok; });
    QVERIFY(failed.wait(20000));
    QVERIFY(replied);
    QCOMPARE(failed.at(0).at(0).toString(), QStringLiteral("mission.pause"));
    QCOMPARE(failed.at(0).at(1).toString(), QStringLiteral("bad-state"));
}

void RobotLinkTest::secondControllerIsBusy() {
    RobotLink first, second;
    QSignalSpy ok(&first, &RobotLink::connected);
    first.connectToRobot(QStringLiteral("127.0.0.1"), port_);
    QVERIFY(ok.wait(20000));
    QSignalSpy refused(&second, &RobotLink::disconnected);
    QSignalSpy why(&second, &RobotLink::requestFailed);
    second.connectToRobot(QStringLiteral("127.0.0.1"), port_);
    QVERIFY(refused.wait(20000));
    // The protocol's code, not the wording of its message (docs/protocol.md: busy).
    QVERIFY(!why.isEmpty());
    QCOMPARE(why.at(0).at(0).toString(), QStringLiteral("hello"));
    QCOMPARE(why.at(0).at(1).toString(), QStringLiteral("busy"));
    QCOMPARE(second.state(), RobotLink::State::Disconnected);
}

// The main window's E-STOP reaches the robot by its toolbar button and by Esc: each time the
// robot, doing something, ends up stopped.
void RobotLinkTest::estopByClickAndByEsc() {
    test_support::isolateSettings();
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    RobotLink* link = window.link();
    QSignalSpy connected(link, &RobotLink::connected);
    QSignalSpy telemetry(link, &RobotLink::telemetryReceived); // subscribed on connecting
    link->connectToRobot(QStringLiteral("127.0.0.1"), port_);
    QVERIFY(connected.wait(20000));
    auto state = [&] {
        return telemetry.isEmpty() ? std::optional<RobotState>()
                                   : telemetry.last().at(0).value<TelemetryEvent>().state;
    };
    QTRY_VERIFY_WITH_TIMEOUT(state().has_value(), 20000);
    // Learning (not stopped) before each E-STOP, so that "stopped" is the E-STOP's doing.
    link->send(LearnStart{"lights", std::nullopt});
    QTRY_VERIFY_WITH_TIMEOUT(state() == RobotState::Learning, 20000);
    QWidget* button = window.findChild<QWidget*>(QStringLiteral("estopButton"));
    QVERIFY(button);
    QTest::mouseClick(button, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(state() == RobotState::Stopped, 20000);
    link->send(LearnStart{"lights", std::nullopt});
    QTRY_VERIFY_WITH_TIMEOUT(state() == RobotState::Learning, 20000);
    QTest::keyClick(&window, Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(state() == RobotState::Stopped, 20000);
}

QTEST_MAIN(RobotLinkTest)
#include "robot_link_test.moc"
