#include "bridge.hpp"

#include "base/sha256.hpp"
#include "vda5050/vda_order.hpp"

#include <QDateTime>
#include <QTextStream>

#include <chrono>

namespace waymark::vda5050 {

using json = nlohmann::ordered_json;
namespace p = waymark::protocol;

namespace {

auto now() {
    return std::chrono::system_clock::now();
}

constexpr size_t kMaxActionStates = 50;

} // namespace

Bridge::Bridge(BridgeOptions options, QObject* parent)
    : QObject(parent), options_(std::move(options)), mqtt_(new MqttClient(options_.mqtt, this)),
      robot_(new studio::RobotLink(this)), headers_(options_.vehicle) {
    robot_->setClientName(QStringLiteral("waymark-vda5050"));
    if (!options_.knownRobots.isEmpty())
        robot_->setKnownRobotsFile(options_.knownRobots);
    view_.map_id = options_.userMap.robot_map_id;
    connect(mqtt_, &MqttClient::connected, this, &Bridge::onMqttConnected);
    connect(mqtt_, &MqttClient::disconnected, this,
            [this](const QString& why) { logLine(QStringLiteral("broker: ") + why); });
    connect(mqtt_, &MqttClient::messageReceived, this, &Bridge::onMessage);
    connect(robot_, &studio::RobotLink::connected, this, &Bridge::onRobotConnected);
    connect(robot_, &studio::RobotLink::disconnected, this, &Bridge::onRobotDisconnected);
    connect(robot_, &studio::RobotLink::telemetryReceived, this, &Bridge::onTelemetry);
    connect(robot_, &studio::RobotLink::missionEventReceived, this, &Bridge::onMissionEvent);
    stateTimer_.setInterval(int(options_.stateIntervalS * 1000));
    connect(&stateTimer_, &QTimer::timeout, this, &Bridge::publishState);
    if (options_.visualizationHz > 0) {
        visualizationTimer_.setInterval(int(1000.0 / options_.visualizationHz));
        connect(&visualizationTimer_, &QTimer::timeout, this, &Bridge::publishVisualization);
    }
    reconnectTimer_.setSingleShot(true);
    reconnectTimer_.setInterval(1000);
    connect(&reconnectTimer_, &QTimer::timeout, this, &Bridge::connectRobot);
}

Bridge::~Bridge() = default;

bool Bridge::start(QString& error) {
    const auto topic = [this](const char* sub) {
        return QString::fromStdString(vda::topicOf(options_.vehicle, sub));
    };
    const json will =
        vda::connectionMessage(headers_.next("connection", now()), "CONNECTIONBROKEN");
    mqtt_->setWill(topic("connection"), QByteArray::fromStdString(will.dump()), 1, true);
    mqtt_->setSubscriptions({topic("order"), topic("instantActions")});
    if (!mqtt_->start(error))
        return false;
    connectRobot();
    stateTimer_.start();
    if (options_.visualizationHz > 0)
        visualizationTimer_.start();
    return true;
}

void Bridge::stop() {
    stateTimer_.stop();
    visualizationTimer_.stop();
    const json offline = vda::connectionMessage(headers_.next("connection", now()), "OFFLINE");
    mqtt_->finish(QString::fromStdString(vda::topicOf(options_.vehicle, "connection")),
                  QByteArray::fromStdString(offline.dump()), true);
}

void Bridge::logLine(const QString& message) {
    QTextStream(stderr) << QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs) << ' '
                        << QString::fromStdString(options_.vehicle.serial_number) << ": " << message
                        << '\n';
    emit log(message);
}

// --- MQTT side

void Bridge::publish(const QString& subtopic, const json& body, int qos, bool retain) {
    mqtt_->publish(QString::fromStdString(vda::topicOf(options_.vehicle, subtopic.toStdString())),
                   QByteArray::fromStdString(body.dump()), qos, retain);
}

void Bridge::onMqttConnected() {
    logLine(QStringLiteral("broker connected"));
    publish(QStringLiteral("connection"),
            vda::connectionMessage(headers_.next("connection", now()), "ONLINE"), 1, true);
    publishFactsheet();
    publishState();
}

void Bridge::publishState() {
    stateTimer_.start(); // the 30 s count starts again after every state
    publish(QStringLiteral("state"),
            vda::stateMessage(headers_.next("state", now()), book_, view_, actions_, errors_), 0,
            false);
}

void Bridge::publishVisualization() {
    publish(QStringLiteral("visualization"),
            vda::visualizationMessage(headers_.next("visualization", now()), view_), 0, false);
}

void Bridge::publishFactsheet() {
    publish(QStringLiteral("factsheet"),
            vda::factsheetMessage(headers_.next("factsheet", now()), 0.5), 0, true);
}

void Bridge::onMessage(const QString& topic, const QByteArray& payload) {
    json message;
    try {
        message = json::parse(payload.toStdString());
    } catch (const json::parse_error& e) {
        addError({"validationError",
                  "the message on " + topic.toStdString() + " is not JSON: " + e.what(),
                  {{"topic", topic.toStdString()}},
                  false});
        publishState();
        return;
    }
    if (topic.endsWith(QLatin1String("/order")))
        onOrder(message);
    else if (topic.endsWith(QLatin1String("/instantActions")))
        onInstantActions(message);
}

void Bridge::addError(const vda::VdaError& e) {
    logLine(QString::fromStdString(e.type + ": " + e.description));
    errors_.push_back(e);
    if (errors_.size() > 20)
        errors_.erase(errors_.begin());
}

bool Bridge::robotReady() const {
    return robot_->state() == studio::RobotLink::State::Connected && graph_ && robotPose_ &&
           !mapMismatch_;
}

void Bridge::onOrder(const json& message) {
    try {
        const vda::Order o = vda::parseOrder(message);
        const auto kind = book_.classify(o);
        if (kind == vda::OrderBook::Kind::Duplicate) {
            logLine(QString::fromStdString("order " + o.order_id + " update " +
                                           std::to_string(o.order_update_id) +
                                           " received again: ignored"));
            return;
        }
        if (!robotReady())
            throw vda::VdaRejection(
                {"orderError",
                 robot_->state() != studio::RobotLink::State::Connected
                     ? "the robot is not connected to the bridge"
                     : (mapMismatch_ ? "the robot holds another map than the user map"
                                     : "the robot has not reported its map and pose yet"),
                 {{"orderId", o.order_id}},
                 false});
        if (kind == vda::OrderBook::Kind::New)
            vda::checkFirstNodeReachable(o.nodes.front(), view_.pose_on_user_map->t, o.order_id,
                                         options_.route);
        vda::OrderBook trial = book_;
        trial.take(o, kind);
        // Every released node must be reachable before anything changes.
        if (const auto base = trial.remainingBase(); !base.empty())
            vda::missionForNodes(base, *robotPose_, *robotMap_, options_.userMap, *graph_,
                                 o.order_id, options_.route);
        book_ = trial;
        std::erase_if(errors_, [](const vda::VdaError& e) { return !e.fatal; });
        if (kind == vda::OrderBook::Kind::New)
            actions_.clear();
        logLine(QString::fromStdString(
            "order " + o.order_id + " update " + std::to_string(o.order_update_id) + " accepted: " +
            std::to_string(trial.remainingBase().size()) + " released nodes ahead"));
        publishState();
        driveOn();
    } catch (const vda::VdaRejection& r) {
        addError(r.error());
        publishState();
    }
}

void Bridge::setAction(const vda::InstantAction& a, const std::string& status,
                       const std::string& result) {
    for (auto& s : actions_)
        if (s.id == a.id) {
            s.status = status, s.result = result;
            return;
        }
    actions_.push_back({a.id, a.type, status, result});
    if (actions_.size() > kMaxActionStates)
        actions_.erase(actions_.begin());
}

void Bridge::onInstantActions(const json& message) {
    std::vector<vda::InstantAction> actions;
    try {
        actions = vda::parseInstantActions(message);
    } catch (const vda::VdaRejection& r) {
        addError(r.error());
        publishState();
        return;
    }
    const bool robotUp = robot_->state() == studio::RobotLink::State::Connected;
    for (const auto& a : actions) {
        logLine(QString::fromStdString("instant action " + a.type + " (" + a.id + ")"));
        if (a.type == "cancelOrder") {
            if (!book_.cancel()) {
                setAction(a, "FAILED", "no order to cancel");
                addError({"noOrderToCancel",
                          "cancelOrder: the vehicle has no order to cancel",
                          {{"actionId", a.id}},
                          false});
                continue;
            }
            if (!missionId_.isEmpty() && robotUp) {
                cancelling_ = true;
                pendingCancel_ = a;
                setAction(a, "RUNNING");
                robot_->send(p::MissionAbort{}, [this](const p::Reply& r) {
                    if (!r.ok && pendingCancel_) { // the mission ended meanwhile
                        setAction(*pendingCancel_, "FINISHED");
                        pendingCancel_.reset();
                        cancelling_ = false;
                        publishState();
                    }
                });
            } else {
                setAction(a, "FINISHED");
            }
        } else if (a.type == "startPause") {
            paused_ = true;
            view_.paused = true;
            if (!missionId_.isEmpty() && robotUp)
                robot_->send(p::MissionPause{});
            setAction(a, "FINISHED");
        } else if (a.type == "stopPause") {
            paused_ = false;
            view_.paused = false;
            if (!missionId_.isEmpty() && robotUp)
                robot_->send(p::MissionResume{});
            setAction(a, "FINISHED");
        } else if (a.type == "stateRequest") {
            setAction(a, "FINISHED");
        } else if (a.type == "factsheetRequest") {
            publishFactsheet();
            setAction(a, "FINISHED");
        } else {
            setAction(a, "FAILED", "a Waymark robot does not know this action");
            addError({"noSuchAction",
                      "instant action " + a.type + " is not supported",
                      {{"actionId", a.id}, {"actionType", a.type}},
                      false});
        }
    }
    publishState();
    driveOn(); // after stopPause
}

// --- Robot side

void Bridge::connectRobot() {
    if (robot_->state() != studio::RobotLink::State::Disconnected)
        return;
    robot_->connectToRobot(options_.robotHost, options_.robotPort, options_.robotToken,
                           p::Role::Controller, options_.robotTls);
}

void Bridge::onRobotConnected() {
    logLine(QStringLiteral("robot connected: %1").arg(robot_->serverName()));
    view_.connected = true;
    robot_->send(p::MapGet{}, [this](const p::Reply& r) {
        graph_.reset();
        robotMap_.reset();
        mapMismatch_ = false;
        std::erase_if(errors_, [](const vda::VdaError& e) { return e.type == "mapMismatch"; });
        if (!r.ok) {
            mapMismatch_ = true;
            addError({"mapMismatch", "the robot holds no map: " + r.error->message, {}, true});
            publishState();
            return;
        }
        try {
            const p::MapGetReply got = p::parseMapGetReply(r.fields);
            if (got.map.is_null())
                throw std::runtime_error("the robot's map is not a lights map");
            robotMap_ = parseRobotMap(got.map, "map.get");
            if (robotMap_->map_id != options_.userMap.robot_map_id)
                throw std::runtime_error("the robot holds map " + robotMap_->map_id +
                                         ", the user map is of map " +
                                         options_.userMap.robot_map_id);
            graph_ = std::make_unique<InstanceGraph>(*robotMap_, options_.userMap);
        } catch (const std::exception& e) {
            graph_.reset();
            robotMap_.reset();
            mapMismatch_ = true;
            addError({"mapMismatch", e.what(), {}, true});
        }
        publishState();
        driveOn();
    });
    robot_->send(p::TelemetrySubscribe{options_.telemetryHz});
}

void Bridge::onRobotDisconnected(const QString& reason) {
    logLine(QStringLiteral("robot: %1").arg(reason));
    const bool was = view_.connected;
    view_.connected = false;
    view_.driving = false;
    view_.pose_on_user_map.reset();
    robotPose_.reset();
    // A mission of ours does not survive the link (the robot stops when its controller goes):
    // what was handed over is driven again, from where the robot stands, once it is back.
    if (!missionId_.isEmpty() || uploading_) {
        missionId_.clear();
        uploading_ = false;
        book_.driveLost();
    }
    if (cancelling_ && pendingCancel_)
        setAction(*pendingCancel_, "FINISHED");
    cancelling_ = false;
    pendingCancel_.reset();
    if (was)
        publishState();
    reconnectTimer_.start();
}

void Bridge::onTelemetry(const p::TelemetryEvent& e) {
    const bool first = !robotPose_;
    const bool wasLocalized = view_.pose_on_user_map.has_value();
    robotPose_ = Pose2(e.pose.x, e.pose.y, e.pose.theta);
    view_.pose_on_user_map = graph_ && e.state != p::RobotState::Learning
                                 ? robotPoseOnUserMap(*graph_, *robotPose_)
                                 : std::nullopt;
    view_.vx = e.velocity.v;
    view_.omega = e.velocity.w;
    const bool driving = e.state == p::RobotState::Navigating;
    // positionInitialized changing is a change a fleet manager waits for (it may send orders).
    const bool changed =
        driving != view_.driving || wasLocalized != view_.pose_on_user_map.has_value();
    view_.driving = driving;
    view_.paused = paused_ || e.state == p::RobotState::Paused;
    if (changed)
        publishState();
    if (first)
        driveOn();
}

void Bridge::driveOn() {
    if (uploading_ || !missionId_.isEmpty() || paused_ || !robotReady())
        return;
    const auto nodes = book_.nextDrive();
    if (nodes.empty())
        return;
    Mission mission;
    try {
        mission = vda::missionForNodes(nodes, *robotPose_, *robotMap_, options_.userMap, *graph_,
                                       book_.orderId() + " to " + nodes.back().id, options_.route);
    } catch (const vda::VdaRejection& r) {
        addError(r.error());
        publishState();
        return;
    }
    std::vector<std::int64_t> seqs;
    for (const auto& n : nodes)
        seqs.push_back(n.sequence_id);
    const std::string text = missionToJson(mission).dump();
    uploading_ = true;
    robot_->send(p::MissionUpload{text, sha256Hex(text)}, [this, seqs](const p::Reply& r) {
        if (!uploading_)
            return; // the link dropped meanwhile
        if (!r.ok) {
            uploading_ = false;
            return driveFailed(QString::fromStdString("mission.upload: " + r.error->message));
        }
        const QString id = QString::fromStdString(p::parseMissionUploadReply(r.fields).mission_id);
        missionId_ = id; // before the start: its events may come before its reply
        waypointSeq_ = seqs;
        robot_->send(p::MissionStart{id.toStdString()}, [this, id, seqs](const p::Reply& s) {
            if (!uploading_ || missionId_ != id)
                return;
            uploading_ = false;
            if (!s.ok) {
                missionId_.clear();
                return driveFailed(QString::fromStdString("mission.start: " + s.error->message));
            }
            book_.handedOver(seqs.back());
            view_.estop = false;
            logLine(QStringLiteral("driving %1 to node sequence %2").arg(id).arg(seqs.back()));
            publishState();
        });
    });
}

void Bridge::driveFailed(const QString& why) {
    addError({"driveError", why.toStdString(), {{"orderId", book_.orderId()}}, false});
    publishState();
}

void Bridge::onMissionEvent(const p::MissionEvent& e) {
    if (QString::fromStdString(e.id) != missionId_)
        return;
    switch (e.state) {
    case p::MissionState::Running:
        if (e.waypoint && *e.waypoint >= 1 && size_t(*e.waypoint) <= waypointSeq_.size()) {
            book_.handedOver(waypointSeq_.back());
            book_.traversed(waypointSeq_[size_t(*e.waypoint) - 1]);
            publishState();
        }
        return;
    case p::MissionState::Done:
        book_.handedOver(waypointSeq_.back());
        book_.traversed(waypointSeq_.back());
        missionId_.clear();
        view_.driving = false;
        logLine(QString::fromStdString("reached node " + book_.lastNodeId()));
        publishState();
        driveOn();
        return;
    case p::MissionState::Aborted:
    case p::MissionState::Failed:
        missionId_.clear();
        view_.driving = false;
        book_.driveLost();
        if (cancelling_) {
            cancelling_ = false;
            if (pendingCancel_)
                setAction(*pendingCancel_, "FINISHED");
            pendingCancel_.reset();
        } else {
            view_.estop = e.reason == "emergency stop";
            addError({"driveError",
                      "the robot's mission " + std::string(p::toString(e.state)) +
                          (e.reason.empty() ? std::string() : ": " + e.reason),
                      {{"orderId", book_.orderId()}},
                      false});
        }
        publishState();
        return;
    }
}

} // namespace waymark::vda5050
