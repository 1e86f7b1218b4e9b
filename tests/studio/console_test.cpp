// The robot console driving a real waymarkd --sim (tiny scenario, sped up): connect, learn the
// tour, stop and fetch the map into the project, build a route on it, tell the robot it is at
// the start, upload and start the mission by clicking the console's buttons, and see it done;
// then drive the way back, pausing, resuming and aborting it from the console.
#include "project_document.hpp"
#include "robot_console.hpp"
#include "robot_link.hpp"

#include "sim_daemon.hpp"

#include <QProcess>

#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

using namespace waymark;
using namespace waymark::protocol;
using namespace waymark::studio;

class ConsoleTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void cleanupTestCase();
    void learnUploadAndDriveFromTheConsole();
    void pauseResumeAndAbortFromTheConsole();

  private:
    QPushButton* button(QWidget& parent, const QString& text);
    // Robot link, project and console shared by the two cases (the second drives the map and
    // the robot position the first left).
    std::unique_ptr<RobotLink> link_;
    std::unique_ptr<ProjectDocument> doc_;
    std::unique_ptr<RobotConsole> console_;
    QProcess daemon_;
    QTemporaryDir dir_;
    quint16 port_ = 0;
};

QPushButton* ConsoleTest::button(QWidget& parent, const QString& text) {
    for (auto* b : parent.findChildren<QPushButton*>())
        if (b->text() == text)
            return b;
    return nullptr;
}

void ConsoleTest::initTestCase() {
    QVERIFY2(!qEnvironmentVariable("WAYMARKD").isEmpty(), "WAYMARKD not set");
    port_ = test_support::startSimDaemon(
        daemon_, QStringLiteral(WAYMARK_SOURCE_DIR "/tests/cli/data/tiny.scenario.json"),
        dir_.filePath(QStringLiteral("port")), {QStringLiteral("--speed"), QStringLiteral("50")});
    QVERIFY(port_ > 0);
}

void ConsoleTest::cleanupTestCase() {
    test_support::stopSimDaemon(daemon_);
}

void ConsoleTest::learnUploadAndDriveFromTheConsole() {
    link_ = std::make_unique<RobotLink>();
    doc_ = std::make_unique<ProjectDocument>();
    console_ = std::make_unique<RobotConsole>(link_.get(), doc_.get());
    RobotLink& link = *link_;
    ProjectDocument& doc = *doc_;
    RobotConsole& console = *console_;
    console.setEndpoint(QStringLiteral("127.0.0.1"), port_);
    console.show();

    QSignalSpy connected(&link, &RobotLink::connected);
    QTest::mouseClick(button(console, QStringLiteral("Connect")), Qt::LeftButton);
    QVERIFY(connected.wait(20000));

    QSignalSpy learn(&link, &RobotLink::learnEventReceived);
    QTest::mouseClick(button(console, QStringLiteral("Start learning")), Qt::LeftButton);
    // The simulated operator drives the scenario's tour (the console has no tour button: a real
    // robot is driven with the arrow keys).
    link.send(LearnTour{{"A", "B", "C", "B"}});
    // The lights passed come first (event.learn "light"), the tour's end last.
    QTRY_VERIFY_WITH_TIMEOUT(!learn.isEmpty() && learn.last().at(0).value<LearnEvent>().state ==
                                                     std::string("tour-done"),
                             120000);
    QVERIFY(learn.size() > 2);
    QCOMPARE(learn.first().at(0).value<LearnEvent>().state, std::string("light"));

    QTest::mouseClick(button(console, QStringLiteral("Stop and fetch map")), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(doc.robotMap() != nullptr, 30000);
    QVERIFY(doc.userMap() != nullptr);

    // A route from the light the robot stopped at back to the light two records before.
    const RobotMap& map = *doc.robotMap();
    const UserLight* last = doc.userMap()->lightOfInstance(map.lights.back().id);
    const UserLight* back = doc.userMap()->lightOfInstance(map.lights[map.lights.size() - 3].id);
    QVERIFY(last && back && last != back);
    doc.addRoute(QStringLiteral("back"));
    doc.addWaypoint({last->id, map.lights.back().id, Eigen::Vector2d::Zero()});
    doc.addWaypoint({back->id, std::nullopt, Eigen::Vector2d::Zero()});
    QVERIFY2(doc.mission().has_value(), qPrintable(doc.conversionError()));

    QSignalSpy failed(&link, &RobotLink::requestFailed);
    QTest::mouseClick(button(console, QStringLiteral("Robot is at route start")), Qt::LeftButton);
    QTest::mouseClick(button(console, QStringLiteral("Upload")), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!console.missionId().isEmpty(), 30000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.at(0).at(2).toString()));

    QSignalSpy missions(&link, &RobotLink::missionEventReceived);
    QTest::mouseClick(button(console, QStringLiteral("Start")), Qt::LeftButton);
    auto finished = [&] {
        for (const auto& args : missions) {
            const auto e = args.at(0).value<MissionEvent>();
            if (e.state != MissionState::Running)
                return true;
        }
        return false;
    };
    QTRY_VERIFY_WITH_TIMEOUT(finished(), 120000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.at(0).at(2).toString()));
    const auto e = missions.last().at(0).value<MissionEvent>();
    QCOMPARE(e.id, console.missionId().toStdString());
    QVERIFY(e.state == MissionState::Done);
}

void ConsoleTest::pauseResumeAndAbortFromTheConsole() {
    QVERIFY(console_ && doc_->mission().has_value());
    RobotLink& link = *link_;
    ProjectDocument& doc = *doc_;
    RobotConsole& console = *console_;
    // The way back: the same route reversed, from where the first mission ended.
    QCOMPARE(doc.currentRoute()->waypoints.size(), size_t(2));
    doc.moveWaypoint(1, 0);
    QVERIFY2(doc.mission().has_value(), qPrintable(doc.conversionError()));

    QSignalSpy failed(&link, &RobotLink::requestFailed);
    QSignalSpy telemetry(&link, &RobotLink::telemetryReceived);
    QSignalSpy missions(&link, &RobotLink::missionEventReceived);
    link.send(TelemetrySubscribe{10.0}); // as the main window does on connecting
    const QString firstId = console.missionId();
    QTest::mouseClick(button(console, QStringLiteral("Robot is at route start")), Qt::LeftButton);
    QTest::mouseClick(button(console, QStringLiteral("Upload")), Qt::LeftButton);
    // Read back and verified: only then is it the console's mission (empty meanwhile).
    QTRY_VERIFY_WITH_TIMEOUT(!console.missionId().isEmpty() && console.missionId() != firstId,
                             30000);
    auto lastState = [&] {
        return telemetry.isEmpty() ? RobotState::Idle
                                   : telemetry.last().at(0).value<TelemetryEvent>().state;
    };
    // Start and Pause at once: the daemon takes requests in order, so the pause lands while
    // the mission has barely begun (a pause outside a mission would be refused).
    QTest::mouseClick(button(console, QStringLiteral("Start")), Qt::LeftButton);
    QTest::mouseClick(button(console, QStringLiteral("Pause")), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(lastState() == RobotState::Paused || !failed.isEmpty(), 30000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.at(0).at(2).toString()));
    // Paused: the robot stands still from one telemetry event to the next.
    const auto pausedAt = telemetry.last().at(0).value<TelemetryEvent>().truth_pose;
    QVERIFY(pausedAt.has_value());
    const int seen = telemetry.count();
    QTRY_VERIFY_WITH_TIMEOUT(telemetry.count() >= seen + 3, 30000);
    const auto still = telemetry.last().at(0).value<TelemetryEvent>();
    QVERIFY(still.state == RobotState::Paused);
    QCOMPARE(still.truth_pose->x, pausedAt->x);
    QCOMPARE(still.truth_pose->y, pausedAt->y);
    // Resume then Pause again: the second pause is accepted only if the resume made the robot
    // navigate again.
    QTest::mouseClick(button(console, QStringLiteral("Resume")), Qt::LeftButton);
    QTest::mouseClick(button(console, QStringLiteral("Pause")), Qt::LeftButton);
    // Abort: the mission ends as aborted and the robot goes idle.
    QTest::mouseClick(button(console, QStringLiteral("Abort")), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!missions.isEmpty() &&
                                 missions.last().at(0).value<MissionEvent>().state ==
                                     MissionState::Aborted,
                             30000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.at(0).at(2).toString()));
    QCOMPARE(missions.last().at(0).value<MissionEvent>().id, console.missionId().toStdString());
    QTRY_VERIFY_WITH_TIMEOUT(lastState() == RobotState::Idle, 30000);
}

QTEST_MAIN(ConsoleTest)
#include "console_test.moc"
