#pragma once

#include "lights/robot_map.hpp"

#include <QObject>

namespace waymark::protocol {
struct LearnEvent;
struct TelemetryEvent;
} // namespace waymark::protocol

namespace waymark::studio {

class RobotLink;

// The robot map as it grows while the robot learns: the trajectory from telemetry (the
// odometry frame of the map being learned) and each light as the robot announces it
// (event.learn "light", docs/protocol.md), labels included. A preview: learn.stop's map
// replaces it.
class LiveLearning : public QObject {
    Q_OBJECT
  public:
    explicit LiveLearning(RobotLink* link, QObject* parent = nullptr);

    // The map so far (no map_id, lights at the robot's position when it saw them).
    const RobotMap& map() const { return map_; }
    // Whether the robot is learning (telemetry says so, or a light was just announced).
    bool active() const { return active_; }

  signals:
    // The map grew (a trajectory row or a light); `newLight` when a light was added.
    void changed(bool newLight);
    // Learning ended (the robot left the learning state).
    void finished();

  private:
    void onTelemetry(const protocol::TelemetryEvent& e);
    void onLearnEvent(const protocol::LearnEvent& e);
    void begin();

    RobotMap map_;
    bool active_ = false;
};

} // namespace waymark::studio
