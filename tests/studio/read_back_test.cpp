// The studio's read-back: after mission.upload the console asks the robot for the stored
// mission (mission.get) and calls it verified only when it is the mission sent. A fake robot
// (a real TCP server speaking the protocol, written here) answers honestly or stores something
// else. It also hands out a topological map, so that the topological dock's destination goes
// through the same upload and read-back.
#include "test_support.hpp"

#include "local_view_widget.hpp"
#include "main_window.hpp"
#include "map_scenes.hpp"
#include "map_view.hpp"
#include "marker_map_dock.hpp"
#include "marker_map_scene.hpp"
#include "project_document.hpp"
#include "robot_console.hpp"
#include "robot_link.hpp"
#include "robot_map_dock.hpp"
#include "topo_map_dock.hpp"
#include "topo_map_view.hpp"

#include "base/sha256.hpp"
#include "markers/marker_mission.hpp"
#include "protocol/frame_codec.hpp"
#include "protocol/messages.hpp"
#include "route/route.hpp"
#include "topo/topo_map_io.hpp"
#include "topo/topo_mission.hpp"

#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTest>

using namespace waymark;
using namespace waymark::protocol;
using namespace waymark::studio;

namespace {

// A robot that keeps the uploaded mission, or with `lie` a mission 1 m off from it.
class FakeRobot : public QObject {
  public:
    explicit FakeRobot(bool lie) : lie_(lie) {
        server_.listen(QHostAddress::LocalHost, 0);
        connect(&server_, &QTcpServer::newConnection, this, [this] {
            socket_ = server_.nextPendingConnection();
            connect(socket_, &QTcpSocket::readyRead, this, &FakeRobot::onData);
        });
    }
    quint16 port() const { return server_.serverPort(); }
    // The mission stored last (canonical text).
    const std::string& stored() const { return stored_; }

  private:
    void onData() {
        const QByteArray bytes = socket_->readAll();
        decoder_.feed(bytes.constData(), static_cast<std::size_t>(bytes.size()));
        while (const auto payload = decoder_.next()) {
            const RequestParse parsed = parseRequest(*payload);
            const auto* request = std::get_if<Request>(&parsed);
            if (!request)
                continue;
            nlohmann::ordered_json fields = nlohmann::ordered_json::object();
            if (std::holds_alternative<Hello>(request->body)) {
                fields = toFields(HelloReply{1, "fake-robot", Role::Controller, true});
            } else if (const auto* up = std::get_if<MissionUpload>(&request->body)) {
                const auto doc = nlohmann::ordered_json::parse(up->mission_json);
                if (isTopoMission(doc)) {
                    TopoMission m = parseTopoMission(doc, "upload");
                    if (lie_)
                        m.destination->distance += 1.0;
                    stored_ = topoMissionToJson(m).dump();
                } else if (doc.value("format", "") == kMarkerMissionFormat) {
                    MarkerMission m = parseMarkerMission(doc, "upload");
                    if (lie_)
                        m.destination.x() += 1.0;
                    stored_ = markerMissionToJson(m).dump();
                } else {
                    Mission m = parseMission(doc, "upload");
                    if (lie_)
                        m.name += " (changed)";
                    stored_ = missionToJson(m).dump();
                }
                fields = toFields(MissionUploadReply{"m1"});
            } else if (std::holds_alternative<LearnStop>(request->body)) {
                fields = toFields(LearnStopReply{"corridors"});
            } else if (std::holds_alternative<MapGet>(request->body)) {
                fields =
                    toFields(MapGetReply{nullptr, nullptr, topoMapToJson(topoMap(), "corridors")});
            } else if (const auto* get = std::get_if<MissionGet>(&request->body)) {
                fields = toFields(MissionGetReply{get->mission_id, stored_, sha256Hex(stored_)});
            }
            const std::string frame = encodeFrame(makeReply(request->id, fields));
            socket_->write(frame.data(), static_cast<qint64>(frame.size()));
        }
    }

    // Two junctions 6 m apart and a corridor nobody drove yet.
    static TopoMap topoMap() {
        TopoMap m;
        m.addNode({0, 0});
        m.addNode({6, 0});
        const int b = m.addStub(0, 0);
        m.branches[size_t(b)].ends[1] = {1, 2};
        m.branches[size_t(b)].length = 6.0;
        m.nodes[1].ports[2] = b;
        m.addStub(1, 1);
        return m;
    }

    bool lie_;
    QTcpServer server_;
    QTcpSocket* socket_ = nullptr;
    FrameDecoder decoder_;
    std::string stored_;
};

} // namespace

class ReadBackTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test_support::isolateSettings(); }
    void aMissionStoredAsSentIsVerified() { run(false); }
    void aMissionStoredOtherwiseIsAnErrorAndCannotStart() { run(true); }
    void theActiveStepIsThatOfTheConsolesVerifiedMission();
    void aRouteMissionStoredOtherwiseIsAnError();
    void aTopologicalPlaceIsUploadedAndVerified();
    void sendTheRobotHereUploadsTheClickedMarkerDestination();

  private:
    void run(bool lie) {
        FakeRobot robot(lie);
        RobotLink link;
        ProjectDocument doc;
        RobotConsole console(&link, &doc);
        console.show();
        QSignalSpy connected(&link, &RobotLink::connected);
        link.connectToRobot(QStringLiteral("127.0.0.1"), robot.port());
        QVERIFY(connected.wait(10000));
        QSignalSpy errors(&console, &RobotConsole::error);
        QSignalSpy messages(&console, &RobotConsole::message);
        console.uploadMarkerMission(0, Eigen::Vector2d(2.0, 0.5));
        auto* label = console.findChild<QLabel*>(QStringLiteral("readBackLabel"));
        QVERIFY(label);
        QPushButton* start = nullptr;
        for (auto* b : console.findChildren<QPushButton*>())
            if (b->text() == QStringLiteral("Start"))
                start = b;
        QVERIFY(start);
        if (!lie) {
            QTRY_VERIFY_WITH_TIMEOUT(label->text().contains(QStringLiteral("verified")), 10000);
            QVERIFY(!label->text().contains(QStringLiteral("NOT")));
            QCOMPARE(console.missionId(), QStringLiteral("m1"));
            QVERIFY(start->isEnabled());
            QVERIFY(errors.isEmpty());
        } else {
            QTRY_VERIFY_WITH_TIMEOUT(!errors.isEmpty(), 10000);
            QCOMPARE(errors.first().first().toString(),
                     QStringLiteral("Mission m1 NOT verified: the robot stored a different "
                                    "mission than the one sent"));
            QVERIFY(label->text().contains(QStringLiteral("NOT verified")));
            QVERIFY(console.missionId().isEmpty()); // nothing to start
            QVERIFY(!start->isEnabled());
        }
    }
};

void ReadBackTest::theActiveStepIsThatOfTheConsolesVerifiedMission() {
    // The studio uploads the document's route (lights mission), the robot stores it as sent;
    // telemetry of that mission highlights the step driven, of another mission nothing.
    FakeRobot robot(false);
    MainWindow window;
    window.show();
    ProjectDocument& doc = *window.document();
    doc.setLearnedMap(test_support::sampleMap().robot());
    const UserMap& user = *doc.userMap();
    doc.addWaypoint(Waypoint{user.lights[0].id, user.lights[0].instances[0], {}});
    doc.addWaypoint(Waypoint{user.lights[2].id, user.lights[2].instances[0], {}});
    QVERIFY(doc.mission().has_value());
    QSignalSpy connected(window.link(), &RobotLink::connected);
    window.link()->connectToRobot(QStringLiteral("127.0.0.1"), robot.port());
    QVERIFY(connected.wait(10000));
    auto* console = window.findChild<RobotConsole*>(QStringLiteral("robotConsole"));
    QVERIFY(console);
    QPushButton* upload = nullptr;
    for (auto* b : console->findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Upload"))
            upload = b;
    QVERIFY(upload);
    QTRY_VERIFY_WITH_TIMEOUT(upload->isEnabled(), 10000);
    QTest::mouseClick(upload, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(console->missionId(), QStringLiteral("m1"), 10000);
    protocol::TelemetryEvent e;
    e.state = protocol::RobotState::Navigating;
    e.mission = protocol::MissionProgress{"m1", 0, 0.2};
    // The robot at the start of the first segment, which the local view shows (the route
    // starts at the light the window is on).
    const auto& first = std::get<SegmentStep>(doc.mission()->steps.front());
    e.pose = {first.from.x(), first.from.y(), 0.0};
    window.document()->setObservationPoint(
        QPointF(user.lights[0].pose.x(), user.lights[0].pose.y()));
    emit window.link()->telemetryReceived(e);
    QVERIFY(window.robotMapDock()->scene()->activeStepItem() != nullptr);
    // ... highlighted in the other two views as well, where they draw the segment's ends.
    QVERIFY(window.userMapScene()->activeSegmentItem() != nullptr);
    const auto onUser = doc.robotPoseOnUserMap(Pose2(first.from, 0.0));
    QVERIFY(onUser.has_value());
    const QRectF drawn = window.userMapScene()->activeSegmentItem()->boundingRect();
    QVERIFY2(drawn.adjusted(-0.5, -0.5, 0.5, 0.5).contains(QPointF(onUser->x(), onUser->y())),
             "the user-map segment starts where the robot's start is carried");
    const auto inView = window.localView()->activeSegmentInView();
    QVERIFY(inView.has_value());
    const auto robotInView = window.localView()->robotInView();
    QVERIFY(robotInView.has_value());
    QVERIFY(std::hypot(inView->first.x() - robotInView->x(), inView->first.y() - robotInView->y()) <
            1e-6);
    e.mission = protocol::MissionProgress{"m7", 0, 0.2};
    emit window.link()->telemetryReceived(e);
    QVERIFY(window.robotMapDock()->scene()->activeStepItem() == nullptr);
    QVERIFY(window.userMapScene()->activeSegmentItem() == nullptr);
    QVERIFY(!window.localView()->activeSegmentInView().has_value());
}

void ReadBackTest::aRouteMissionStoredOtherwiseIsAnError() {
    // The document's route uploaded from the console, stored by the robot with another name:
    // the read-back says so as an error, and there is no mission to start.
    FakeRobot robot(true);
    MainWindow window;
    window.show();
    ProjectDocument& doc = *window.document();
    doc.setLearnedMap(test_support::sampleMap().robot());
    const UserMap& user = *doc.userMap();
    doc.addWaypoint(Waypoint{user.lights[0].id, user.lights[0].instances[0], {}});
    doc.addWaypoint(Waypoint{user.lights[2].id, user.lights[2].instances[0], {}});
    QVERIFY(doc.mission().has_value());
    QSignalSpy connected(window.link(), &RobotLink::connected);
    window.link()->connectToRobot(QStringLiteral("127.0.0.1"), robot.port());
    QVERIFY(connected.wait(10000));
    auto* console = window.findChild<RobotConsole*>(QStringLiteral("robotConsole"));
    QVERIFY(console);
    QSignalSpy errors(console, &RobotConsole::error);
    QPushButton *upload = nullptr, *start = nullptr;
    for (auto* b : console->findChildren<QPushButton*>()) {
        if (b->text() == QStringLiteral("Upload"))
            upload = b;
        if (b->text() == QStringLiteral("Start"))
            start = b;
    }
    QVERIFY(upload && start);
    QTRY_VERIFY_WITH_TIMEOUT(upload->isEnabled(), 10000);
    QTest::mouseClick(upload, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!errors.isEmpty(), 10000);
    QCOMPARE(errors.first().first().toString(),
             QStringLiteral("Mission m1 NOT verified: the robot stored a different mission than "
                            "the one sent"));
    QVERIFY(robot.stored().find("(changed)") != std::string::npos);
    QVERIFY(console->missionId().isEmpty());
    QVERIFY(!start->isEnabled());
    QVERIFY(window.lastMessage().contains(QStringLiteral("NOT verified")));
}

void ReadBackTest::aTopologicalPlaceIsUploadedAndVerified() {
    // "Stop and fetch map" brings the robot's topological map into its dock; a place picked
    // there and sent goes through mission.upload and the read-back like any mission.
    FakeRobot robot(false);
    MainWindow window;
    window.show();
    QSignalSpy connected(window.link(), &RobotLink::connected);
    window.link()->connectToRobot(QStringLiteral("127.0.0.1"), robot.port());
    QVERIFY(connected.wait(10000));
    auto* console = window.findChild<RobotConsole*>(QStringLiteral("robotConsole"));
    QVERIFY(console);
    QPushButton* stop = nullptr;
    for (auto* b : console->findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Stop and fetch map"))
            stop = b;
    QVERIFY(stop);
    QTRY_VERIFY_WITH_TIMEOUT(stop->isEnabled(), 10000);
    QSignalSpy received(console, &RobotConsole::topoMapReceived);
    QTest::mouseClick(stop, Qt::LeftButton);
    QVERIFY(received.wait(10000));
    TopoMapDock* dock = window.topoMapDock();
    QVERIFY(dock->hasMap());
    QCOMPARE(dock->mapId(), QStringLiteral("corridors"));
    QCOMPARE(dock->topoMap().nodes.size(), size_t(2));
    QCOMPARE(dock->view()->stubItems().size(), size_t(1));

    dock->renameNode(0, QStringLiteral("lab")); // the robot still calls it n1
    emit dock->view()->placeClicked(QStringLiteral("lab"), QStringLiteral("n2"), 2.5,
                                    QPointF(2.5, 0));
    QVERIFY(dock->sendButton()->isEnabled());
    QTest::mouseClick(dock->sendButton(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(console->missionId(), QStringLiteral("m1"), 10000);
    const TopoMission stored =
        parseTopoMission(nlohmann::ordered_json::parse(robot.stored()), "stored");
    QCOMPARE(stored.map_id, std::string("corridors"));
    QVERIFY(stored.destination.has_value());
    QCOMPARE(*stored.destination, (TopoPlace{"n1", "n2", 2.5}));
}

void ReadBackTest::sendTheRobotHereUploadsTheClickedMarkerDestination() {
    // The marker map's "Send the robot here", end to end through the main window: a click on
    // the map sets the destination, the button uploads a marker mission to it through the
    // console, and the robot stores that destination in that global map.
    FakeRobot robot(false);
    MainWindow window;
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy connected(window.link(), &RobotLink::connected);
    window.link()->connectToRobot(QStringLiteral("127.0.0.1"), robot.port());
    QVERIFY(connected.wait(10000));
    auto* console = window.findChild<RobotConsole*>(QStringLiteral("robotConsole"));
    QVERIFY(console);
    MarkerMap map;
    GlobalMap g;
    g.id = 3;
    g.observation_points = {{"P1", Pose2(0, 0, 0)}, {"P2", Pose2(4, 0, 0)}};
    MappedCode c;
    c.label = "A01";
    c.pose = Pose2(2, 1, -M_PI / 2);
    c.height_m = 0.55;
    c.size_m = 0.08;
    c.samples = 15;
    g.codes[c.label] = c;
    g.links = {{"P1", "P2"}};
    g.joins = {{"P1", "P2", "A01"}};
    map.global_maps = {g};
    MarkerMapDock* dock = window.markerMapDock();
    dock->show();
    dock->raise();
    dock->showMarkerMap(map, QStringLiteral("test"));
    QTRY_VERIFY(dock->view()->isVisible() && dock->view()->viewport()->width() > 50);
    const QPoint at = dock->view()->mapFromScene(dock->scene()->mapToScene(0, {3.0, 0.5}));
    QVERIFY(dock->view()->viewport()->rect().contains(at));
    // The map point that pixel stands for, as the view draws it.
    const QPointF clicked = dock->view()->mapToScene(at);
    QTest::mouseClick(dock->view()->viewport(), Qt::LeftButton, {}, at);
    QPushButton* send = nullptr;
    for (auto* b : dock->findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Send the robot here"))
            send = b;
    QVERIFY(send);
    QVERIFY(send->isEnabled());
    QTest::mouseClick(send, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(console->missionId(), QStringLiteral("m1"), 10000);
    const MarkerMission stored =
        parseMarkerMission(nlohmann::ordered_json::parse(robot.stored()), "stored");
    QCOMPARE(stored.global_map, 3);
    const auto hit = dock->scene()->sceneToMap(clicked);
    QVERIFY(hit.has_value());
    QCOMPARE(hit->first, 0);
    const Eigen::Vector2d expected = hit->second;
    QVERIFY2((stored.destination - expected).norm() < 1e-3,
             qPrintable(QStringLiteral("stored %1, %2; clicked %3, %4")
                            .arg(stored.destination.x())
                            .arg(stored.destination.y())
                            .arg(expected.x())
                            .arg(expected.y())));
    QVERIFY((stored.destination - Eigen::Vector2d(3.0, 0.5)).norm() < 0.2);
}

QTEST_MAIN(ReadBackTest)
#include "read_back_test.moc"
