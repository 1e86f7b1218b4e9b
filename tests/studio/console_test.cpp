// The robot console driving a real waymarkd --sim (tiny scenario, sped up): connect, learn the
// tour, stop and fetch the map into the project, build a route on it, tell the robot it is at
// the start, upload and start the mission by clicking the console's buttons, and see it done.
#include "project_document.hpp"
#include "robot_console.hpp"
#include "robot_link.hpp"

#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace waymark;
using namespace waymark::protocol;
using namespace waymark::studio;

class ConsoleTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void cleanupTestCase();
    void learnUploadAndDriveFromTheConsole();

  private:
    QPushButton* button(QWidget& parent, const QString& text);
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
    const QString exe = qEnvironmentVariable("WAYMARKD");
    QVERIFY2(!exe.isEmpty(), "WAYMARKD not set");
    const QString portFile = dir_.filePath(QStringLiteral("port"));
    daemon_.setProcessChannelMode(QProcess::ForwardedChannels);
    daemon_.start(exe, {QStringLiteral("--sim"),
                        QStringLiteral(WAYMARK_SOURCE_DIR "/tests/cli/data/tiny.scenario.json"),
                        QStringLiteral("--listen"), QStringLiteral("127.0.0.1:0"),
                        QStringLiteral("--port-file"), portFile, QStringLiteral("--speed"),
                        QStringLiteral("50")});
    QVERIFY(daemon_.waitForStarted(10000));
    QTRY_VERIFY_WITH_TIMEOUT(QFile(portFile).size() > 0, 30000);
    QFile f(portFile);
    QVERIFY(f.open(QIODevice::ReadOnly));
    port_ = static_cast<quint16>(f.readAll().trimmed().toUInt());
}

void ConsoleTest::cleanupTestCase() {
    if (daemon_.state() != QProcess::NotRunning) {
        daemon_.terminate();
        daemon_.waitForFinished(10000);
    }
}

void ConsoleTest::learnUploadAndDriveFromTheConsole() {
    RobotLink link;
    ProjectDocument doc;
    RobotConsole console(&link, &doc);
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
    QTRY_VERIFY_WITH_TIMEOUT(!learn.isEmpty(), 120000);
    QCOMPARE(learn.at(0).at(0).value<LearnEvent>().state, std::string("tour-done"));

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

QTEST_MAIN(ConsoleTest)
#include "console_test.moc"
