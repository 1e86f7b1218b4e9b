#pragma once

#include "mqtt_client.hpp"
#include "robot_link.hpp"

#include "lights/robot_map.hpp"
#include "lights/user_map.hpp"
#include "route/instance_graph.hpp"
#include "vda5050/order_book.hpp"
#include "vda5050/order_route.hpp"
#include "vda5050/vda_messages.hpp"

#include <QObject>
#include <QTimer>

#include <memory>
#include <optional>
#include <vector>

namespace waymark::vda5050 {

struct BridgeOptions {
    MqttOptions mqtt;
    QString robotHost = QStringLiteral("127.0.0.1");
    quint16 robotPort = 7600;
    QString robotToken;
    bool robotTls = false;
    QString knownRobots; // empty: the default list
    UserMap userMap;
    vda::VehicleId vehicle;
    double stateIntervalS = 30.0; // the spec's longest gap between two states
    double visualizationHz = 1.0; // 0: no visualization topic
    double telemetryHz = 5.0;     // what the bridge asks of the robot
    vda::OrderRouteParams route;
};

// One Waymark robot as a VDA 5050 vehicle: orders and instant actions from the broker become
// missions on waymarkd (converted on the user map, with jumps), and the robot's telemetry and
// mission events become the vehicle's state. Survives the loss of either side: the MQTT client
// reconnects by itself, the robot link is retried every second, and an order cut off by a
// robot restart is driven on from where the robot stands (VDA 5050 §6.2).
class Bridge : public QObject {
    Q_OBJECT
  public:
    explicit Bridge(BridgeOptions options, QObject* parent = nullptr);
    ~Bridge() override;

    // Connects to both sides; false with `error` when the MQTT client cannot start.
    bool start(QString& error);
    // Publishes OFFLINE and disconnects from the broker cleanly.
    void stop();

  signals:
    void log(const QString& message);

  private:
    // MQTT side
    void onMqttConnected();
    void onMessage(const QString& topic, const QByteArray& payload);
    void onOrder(const nlohmann::ordered_json& message);
    void onInstantActions(const nlohmann::ordered_json& message);
    void publish(const QString& subtopic, const nlohmann::ordered_json& body, int qos, bool retain);
    void publishState();
    void publishVisualization();
    void publishFactsheet();

    // Robot side
    void connectRobot();
    void onRobotConnected();
    void onRobotDisconnected(const QString& reason);
    void onTelemetry(const protocol::TelemetryEvent& e);
    void onMissionEvent(const protocol::MissionEvent& e);
    // Hands the next released nodes to the robot as one mission, when nothing else runs.
    void driveOn();
    void driveFailed(const QString& why);
    bool robotReady() const;

    void addError(const vda::VdaError& e);
    void setAction(const vda::InstantAction& a, const std::string& status,
                   const std::string& result = {});
    void logLine(const QString& message);

    BridgeOptions options_;
    MqttClient* mqtt_;
    studio::RobotLink* robot_;
    QTimer stateTimer_, visualizationTimer_, reconnectTimer_;
    vda::HeaderCounter headers_;
    vda::OrderBook book_;
    std::vector<vda::VdaError> errors_;
    std::vector<vda::ActionState> actions_;
    vda::RobotView view_;

    std::optional<RobotMap> robotMap_;
    std::unique_ptr<InstanceGraph> graph_;
    std::optional<Pose2> robotPose_; // robot-map frame, from telemetry
    bool mapMismatch_ = false;

    // The mission under way: its id and the sequence id of each route waypoint after the first.
    QString missionId_;
    std::vector<std::int64_t> waypointSeq_;
    bool uploading_ = false; // a mission upload or start is in flight
    bool paused_ = false;    // startPause: no drive starts, the running one halts
    bool cancelling_ = false;
    std::optional<vda::InstantAction> pendingCancel_;
};

} // namespace waymark::vda5050
