// The robot console in markers mode against a real `waymarkd --sim` on the small corridor:
// choose DataMatrix codes, start learning, mark two observation points where the simulated
// operator put the robot, stop, and receive the marker map (one global map joining both);
// then upload a destination mission from the console and watch the robot walk there.
#include "project_document.hpp"
#include "robot_console.hpp"
#include "robot_link.hpp"

#include "sim_daemon.hpp"
#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>

#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace waymark;
using namespace waymark::protocol;
using namespace waymark::studio;

class ConsoleMarkersTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void cleanupTestCase();
    void learnTwoObservationPointsFromTheConsole();
    void theRobotLearnsOnItsOwnFromTheConsole();

  private:
    QPushButton* button(QWidget& parent, const QString& text);
    QProcess daemon_;
    QTemporaryDir dir_;
    quint16 port_ = 0;
};

QPushButton* ConsoleMarkersTest::button(QWidget& parent, const QString& text) {
    for (auto* b : parent.findChildren<QPushButton*>())
        if (b->text() == text)
            return b;
    return nullptr;
}

void ConsoleMarkersTest::initTestCase() {
    QVERIFY2(!qEnvironmentVariable("WAYMARKD").isEmpty(), "WAYMARKD not set");
    port_ = test_support::startSimDaemon(
        daemon_,
        QStringLiteral(WAYMARK_SOURCE_DIR
                       "/tests/data/markers_scenarios/corridor-mini.scenario.json"),
        dir_.filePath(QStringLiteral("port")), {QStringLiteral("--speed"), QStringLiteral("200")});
    QVERIFY(port_ > 0);
}

void ConsoleMarkersTest::cleanupTestCase() {
    test_support::stopSimDaemon(daemon_);
}

void ConsoleMarkersTest::learnTwoObservationPointsFromTheConsole() {
    RobotLink link;
    ProjectDocument doc;
    RobotConsole console(&link, &doc);
    console.setEndpoint(QStringLiteral("127.0.0.1"), port_);
    console.show();
    QSignalSpy connected(&link, &RobotLink::connected);
    QTest::mouseClick(button(console, QStringLiteral("Connect")), Qt::LeftButton);
    QVERIFY(connected.wait(20000));

    auto* modality = console.findChild<QComboBox*>();
    QVERIFY(modality);
    modality->setCurrentIndex(modality->findData(QStringLiteral("markers")));
    // The mark button now marks observation points.
    QPushButton* mark = button(console, QStringLiteral("Mark observation point"));
    QVERIFY(mark);
    QSignalSpy failed(&link, &RobotLink::requestFailed);
    QSignalSpy messages(&console, &RobotConsole::message);
    QTest::mouseClick(button(console, QStringLiteral("Start learning")), Qt::LeftButton);

    QLineEdit* name = nullptr;
    for (auto* e : console.findChildren<QLineEdit*>())
        if (e->placeholderText().startsWith(QStringLiteral("observation point")))
            name = e;
    QVERIFY(name);
    auto mapped = [&](const QString& point) {
        for (const auto& args : messages)
            if (args.at(0).toString().startsWith(
                    QStringLiteral("Observation point %1 mapped").arg(point)))
                return true;
        return false;
    };
    // The simulated operator carries the robot to each point (sim.place), as a person would.
    for (const auto& [point, x] :
         {std::pair{QStringLiteral("O1"), 1.0}, {QStringLiteral("O2"), 2.5}}) {
        link.send(SimPlace{x, 0.0, 0.0});
        name->setText(point);
        QTest::mouseClick(mark, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(mapped(point) || !failed.isEmpty(), 120000);
        QVERIFY2(failed.isEmpty(),
                 failed.isEmpty() ? "" : qPrintable(failed.at(0).at(2).toString()));
    }

    QSignalSpy received(&console, &RobotConsole::markerMapReceived);
    QTest::mouseClick(button(console, QStringLiteral("Stop and fetch map")), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!received.isEmpty() || !failed.isEmpty(), 30000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.at(0).at(2).toString()));
    const auto map = received.at(0).at(0).value<MarkerMap>();
    QCOMPARE(map.local_maps.size(), size_t(2));
    QCOMPARE(map.global_maps.size(), size_t(1)); // O1 and O2 share codes
    QCOMPARE(map.global_maps[0].observation_points.size(), size_t(2));
    // O2 is 1.5 m ahead of O1 in the learned map.
    const Pose2 o1 = map.global_maps[0].observation_points.at("O1");
    const Pose2 o2 = map.global_maps[0].observation_points.at("O2");
    QVERIFY(std::abs((o2.t - o1.t).norm() - 1.5) < 0.1);
    QVERIFY(doc.robotMap() == nullptr); // the lights project is untouched

    // Back 1 m toward O1: map (o1 + 0.5 m along O1's heading), world (1.5, 0).
    const Eigen::Vector2d goal = o1 * Eigen::Vector2d(0.5, 0.0);
    QSignalSpy telemetry(&link, &RobotLink::telemetryReceived);
    QSignalSpy missions(&link, &RobotLink::missionEventReceived);
    link.send(TelemetrySubscribe{10.0});
    const QString before = console.missionId();
    console.uploadMarkerMission(map.global_maps[0].id, goal);
    QTRY_VERIFY_WITH_TIMEOUT((!console.missionId().isEmpty() && console.missionId() != before) ||
                                 !failed.isEmpty(),
                             30000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.at(0).at(2).toString()));
    QTest::mouseClick(button(console, QStringLiteral("Start")), Qt::LeftButton);
    auto ended = [&] {
        for (const auto& args : missions)
            if (args.at(0).value<MissionEvent>().state != MissionState::Running)
                return true;
        return false;
    };
    QTRY_VERIFY_WITH_TIMEOUT(ended() || !failed.isEmpty(), 120000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.at(0).at(2).toString()));
    QVERIFY(missions.last().at(0).value<MissionEvent>().state == MissionState::Done);
    const int seen = telemetry.count();
    QTRY_VERIFY_WITH_TIMEOUT(telemetry.count() > seen, 30000);
    const auto truth = telemetry.last().at(0).value<TelemetryEvent>().truth_pose;
    QVERIFY(truth.has_value());
    QVERIFY2(std::hypot(truth->x - 1.5, truth->y) < 0.15, // 0.1 m arrival + localisation
             qPrintable(QStringLiteral("ended at %1, %2").arg(truth->x).arg(truth->y)));
}

// "The robot chooses its points": learn.start mode auto. The box is for markers only; the
// robot explores, says so, and the fetched map has its own points, linked by walked passages.
void ConsoleMarkersTest::theRobotLearnsOnItsOwnFromTheConsole() {
    RobotLink link;
    ProjectDocument doc;
    RobotConsole console(&link, &doc);
    console.setEndpoint(QStringLiteral("127.0.0.1"), port_);
    console.show();
    QSignalSpy connected(&link, &RobotLink::connected);
    QTest::mouseClick(button(console, QStringLiteral("Connect")), Qt::LeftButton);
    QVERIFY(connected.wait(20000));
    auto* modality = console.findChild<QComboBox*>();
    auto* autoLearn = console.findChild<QCheckBox*>(QStringLiteral("autoLearnCheck"));
    QVERIFY(modality && autoLearn);
    modality->setCurrentIndex(modality->findData(QStringLiteral("lights")));
    QVERIFY(!autoLearn->isEnabled());
    modality->setCurrentIndex(modality->findData(QStringLiteral("markers")));
    QVERIFY(autoLearn->isEnabled());
    QTest::mouseClick(autoLearn, Qt::LeftButton, {}, QPoint(8, autoLearn->height() / 2));
    QVERIFY(autoLearn->isChecked());
    QSignalSpy failed(&link, &RobotLink::requestFailed);
    QSignalSpy messages(&console, &RobotConsole::message);
    QTest::mouseClick(button(console, QStringLiteral("Start learning")), Qt::LeftButton);
    const auto explored = [&] {
        for (const auto& args : messages)
            if (args.at(0).toString().startsWith(QStringLiteral("The robot explored on its own")))
                return true;
        return false;
    };
    QTRY_VERIFY_WITH_TIMEOUT(explored() || !failed.isEmpty(), 240000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.at(0).at(2).toString()));
    QSignalSpy received(&console, &RobotConsole::markerMapReceived);
    QTest::mouseClick(button(console, QStringLiteral("Stop and fetch map")), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!received.isEmpty() || !failed.isEmpty(), 30000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.at(0).at(2).toString()));
    const auto map = received.at(0).at(0).value<MarkerMap>();
    QVERIFY(map.local_maps.size() >= 3);
    QCOMPARE(QString::fromStdString(map.local_maps[0].observation_point), QStringLiteral("P1"));
    QCOMPARE(QString::fromStdString(map.local_maps[1].walked_from), QStringLiteral("P1"));
    QCOMPARE(map.global_maps.size(), size_t(1));
    QVERIFY(!map.global_maps[0].passages.empty());
    QVERIFY(map.global_maps[0].codes.size() >= 5);
}

QTEST_MAIN(ConsoleMarkersTest)
#include "console_markers_test.moc"
