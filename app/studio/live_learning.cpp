#include "live_learning.hpp"

#include "robot_link.hpp"

#include "base/input_error.hpp"
#include "protocol/learn_events.hpp"
#include "protocol/messages.hpp"

#include <algorithm>

namespace waymark::studio {

using namespace waymark::protocol;

namespace {
constexpr double kRowSpacing = 0.2; // m between trajectory rows kept for drawing
} // namespace

LiveLearning::LiveLearning(RobotLink* link, QObject* parent) : QObject(parent) {
    connect(link, &RobotLink::telemetryReceived, this, &LiveLearning::onTelemetry);
    connect(link, &RobotLink::learnEventReceived, this, &LiveLearning::onLearnEvent);
}

void LiveLearning::begin() {
    map_ = RobotMap{};
    active_ = true;
}

void LiveLearning::onTelemetry(const TelemetryEvent& e) {
    if (e.state != RobotState::Learning) {
        if (active_) {
            active_ = false;
            emit finished();
        }
        return;
    }
    if (!active_)
        begin();
    const Pose2 pose(e.pose.x, e.pose.y, e.pose.theta);
    if (!map_.trajectory.empty() && (map_.trajectory.back().pose.t - pose.t).norm() < kRowSpacing)
        return;
    map_.trajectory.push_back({e.t, pose});
    emit changed(false);
}

void LiveLearning::onLearnEvent(const LearnEvent& e) {
    if (e.state != protocol::LearnedLight::kState)
        return;
    if (!active_)
        begin();
    try {
        const protocol::LearnedLight announced = *protocol::learnedLight(e);
        const std::string id = announced.id;
        RobotMapLight light;
        light.id = id;
        light.pose = Pose2(announced.x, announced.y, 0.0);
        light.crossing = announced.crossing;
        light.index = map_.trajectory.empty() ? 0 : map_.trajectory.size() - 1;
        auto it = std::find_if(map_.lights.begin(), map_.lights.end(),
                               [&](const RobotMapLight& l) { return l.id == id; });
        const bool added = it == map_.lights.end();
        if (added)
            map_.lights.push_back(light);
        else
            it->crossing = light.crossing; // a label given after the announcement
        emit changed(added);
    } catch (const InputError&) {
        // A malformed announcement is a preview lost, not an error: learn.stop's map decides.
    }
}

} // namespace waymark::studio
