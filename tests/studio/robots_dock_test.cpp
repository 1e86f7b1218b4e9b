// Several robots in one studio: two simulated waymarkd added in the Robots dock by typing and
// clicking, each watched over its own link; the one that holds the project's map is drawn on
// the user map with its name; the list is undoable and saved with the project; "Drive this
// robot" hands the selected robot to the console, so missions go to it.
#include "main_window.hpp"
#include "map_scenes.hpp"
#include "project_document.hpp"
#include "robot_console.hpp"
#include "robot_link.hpp"
#include "robot_map_dock.hpp"
#include "robots_dock.hpp"
#include "sim_daemon.hpp"
#include "test_support.hpp"

#include <QFile>
#include <QGraphicsSimpleTextItem>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace waymark;
using namespace waymark::protocol;
using namespace waymark::studio;

class RobotsDockTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void cleanupTestCase();
    void twoRobotsWatchedAndTheSelectedOneDriven();

  private:
    QProcess alpha_, beta_;
    QTemporaryDir dir_;
    quint16 alphaPort_ = 0, betaPort_ = 0;
};

void RobotsDockTest::initTestCase() {
    test_support::isolateSettings();
    QVERIFY2(!qEnvironmentVariable("WAYMARKD").isEmpty(), "WAYMARKD not set");
    const QString scenario =
        QStringLiteral(WAYMARK_SOURCE_DIR "/tests/cli/data/tiny.scenario.json");
    const QStringList fast{QStringLiteral("--speed"), QStringLiteral("50")};
    alphaPort_ = test_support::startSimDaemon(alpha_, scenario, dir_.filePath("alpha"), fast);
    // Beta requires a token: the dock must give it (typed in, never saved).
    QFile token(dir_.filePath("token"));
    QVERIFY(token.open(QIODevice::WriteOnly));
    token.write("beta-secret\n");
    token.close();
    betaPort_ = test_support::startSimDaemon(
        beta_, scenario, dir_.filePath("beta"),
        fast + QStringList{QStringLiteral("--token-file"), dir_.filePath("token")});
    QVERIFY(alphaPort_ > 0 && betaPort_ > 0);
}

void RobotsDockTest::cleanupTestCase() {
    test_support::stopSimDaemon(alpha_);
    test_support::stopSimDaemon(beta_);
}

namespace {

void addRobot(RobotsDock& dock, const QString& name, quint16 port, const QString& token = {}) {
    auto* nameEdit = dock.findChild<QLineEdit*>(QStringLiteral("robotName"));
    auto* address = dock.findChild<QLineEdit*>(QStringLiteral("robotAddress"));
    QTest::keyClicks(nameEdit, name);
    QTest::keyClicks(address, QStringLiteral("127.0.0.1:%1").arg(port));
    if (!token.isEmpty())
        QTest::keyClicks(dock.findChild<QLineEdit*>(QStringLiteral("robotToken")), token);
    QTest::mouseClick(dock.findChild<QPushButton*>(QStringLiteral("addRobot")), Qt::LeftButton);
}

QString cell(const RobotsDock& dock, int row, int column) {
    const auto* item = dock.table()->item(row, column);
    return item ? item->text() : QString();
}

// Learns the tiny tour on the robot at `port` (as its controller for a moment) and returns the
// map it then holds.
RobotMap learnOn(quint16 port) {
    RobotLink link;
    QSignalSpy connected(&link, &RobotLink::connected);
    link.connectToRobot(QStringLiteral("127.0.0.1"), port);
    if (!connected.wait(20000))
        throw std::runtime_error("no connection");
    QSignalSpy learn(&link, &RobotLink::learnEventReceived);
    link.send(LearnStart{"lights", {}});
    link.send(LearnTour{{"A", "B", "C", "B"}});
    for (int i = 0; i < 2400; ++i) {
        if (!learn.isEmpty() && learn.last().at(0).value<LearnEvent>().state == "tour-done")
            break;
        QTest::qWait(50);
    }
    std::optional<RobotMap> map;
    link.send(LearnStop{});
    link.send(MapGet{}, [&](const Reply& r) {
        if (r.ok)
            map = parseRobotMap(parseMapGetReply(r.fields).map, "map.get");
    });
    for (int i = 0; i < 400 && !map; ++i)
        QTest::qWait(50);
    if (!map)
        throw std::runtime_error("no map");
    return *map;
}

} // namespace

void RobotsDockTest::twoRobotsWatchedAndTheSelectedOneDriven() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    RobotsDock& dock = *window.robotsDock();
    ProjectDocument& doc = *window.document();

    // The project's map is the one alpha learns; beta holds none.
    doc.setLearnedMap(learnOn(alphaPort_));
    QVERIFY(doc.userMap());

    addRobot(dock, QStringLiteral("alpha"), alphaPort_);
    addRobot(dock, QStringLiteral("beta"), betaPort_, QStringLiteral("beta-secret"));
    QCOMPARE(dock.table()->rowCount(), 2);
    QCOMPARE(cell(dock, 0, RobotsDock::Name), QStringLiteral("alpha"));
    QCOMPARE(cell(dock, 1, RobotsDock::Address), QStringLiteral("127.0.0.1:%1").arg(betaPort_));
    for (int row : {0, 1}) {
        QTRY_COMPARE_WITH_TIMEOUT(cell(dock, row, RobotsDock::Link), QStringLiteral("connected"),
                                  20000);
        QTRY_VERIFY_WITH_TIMEOUT(!cell(dock, row, RobotsDock::State).isEmpty(), 20000);
        QCOMPARE(dock.linkOf(row)->state(), RobotLink::State::Connected);
    }
    // Alpha stands on the project's map: a position, and its marker and name on the user map.
    QTRY_VERIFY_WITH_TIMEOUT(cell(dock, 0, RobotsDock::Position).contains(','), 20000);
    QTRY_COMPARE_WITH_TIMEOUT(cell(dock, 1, RobotsDock::Position), QStringLiteral("no map"), 20000);
    QTRY_COMPARE_WITH_TIMEOUT(window.userMapScene()->fleetItems().size(), size_t(2), 20000);
    const auto* label =
        dynamic_cast<QGraphicsSimpleTextItem*>(window.userMapScene()->fleetItems()[1]);
    QVERIFY(label);
    QCOMPARE(label->text(), QStringLiteral("alpha"));
    // And on the robot map, at the robot's own estimate.
    QCOMPARE(window.robotMapDock()->scene()->fleetItems().size(), size_t(2));

    // The list is an edit: undone and redone, saved and reopened.
    doc.undoStack()->undo();
    QCOMPARE(dock.table()->rowCount(), 1);
    doc.undoStack()->redo();
    QCOMPARE(dock.table()->rowCount(), 2);
    const QString path = dir_.filePath("fleet.waymark");
    QString error;
    QVERIFY2(doc.save(path, &error), qPrintable(error));
    QFile saved(path);
    QVERIFY(saved.open(QIODevice::ReadOnly));
    QVERIFY(!saved.readAll().contains("beta-secret")); // the token stays out of the file
    doc.newProject();
    QCOMPARE(dock.table()->rowCount(), 0);
    QVERIFY2(doc.open(path, &error), qPrintable(error));
    QCOMPARE(dock.table()->rowCount(), 2);
    QCOMPARE(doc.robots()[1].port, int(betaPort_));
    QTRY_COMPARE_WITH_TIMEOUT(cell(dock, 1, RobotsDock::Link), QStringLiteral("connected"), 20000);

    // "Drive this robot" on beta: the console becomes beta's controller.
    dock.table()->selectRow(1);
    QSignalSpy connected(window.link(), &RobotLink::connected);
    QTest::mouseClick(dock.findChild<QPushButton*>(QStringLiteral("driveRobot")), Qt::LeftButton);
    QVERIFY(connected.wait(20000));
    auto* console = window.findChild<RobotConsole*>(QStringLiteral("robotConsole"));
    QVERIFY(console);
    const auto spins = console->findChildren<QSpinBox*>();
    bool portShown = false;
    for (const auto* s : spins)
        portShown |= s->value() == betaPort_;
    QVERIFY(portShown);
    // The controller's requests reach beta: a status as the controller answers with beta's
    // (map-less) state.
    std::optional<bool> hasMap;
    window.link()->send(StatusRequest{}, [&](const Reply& r) {
        hasMap = parseStatusReply(r.fields).map_id.has_value();
    });
    QTRY_VERIFY_WITH_TIMEOUT(hasMap.has_value(), 10000);
    QCOMPARE(*hasMap, false);
    // Removing a robot ends its link.
    dock.table()->selectRow(0);
    QTest::mouseClick(dock.findChild<QPushButton*>(QStringLiteral("removeRobot")), Qt::LeftButton);
    QCOMPARE(dock.table()->rowCount(), 1);
    QCOMPARE(cell(dock, 0, RobotsDock::Name), QStringLiteral("beta"));
    QTRY_COMPARE_WITH_TIMEOUT(window.userMapScene()->fleetItems().size(), size_t(0), 10000);
    QCOMPARE(window.robotMapDock()->scene()->fleetItems().size(), size_t(0));
}

QTEST_MAIN(RobotsDockTest)
#include "robots_dock_test.moc"
