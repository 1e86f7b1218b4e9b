#include "load_run.hpp"

#include "base/sha256.hpp"

#include <QFile>

#include <algorithm>
#include <csignal>
#include <numeric>

namespace waymark::load {

namespace {

using namespace protocol;
using Json = nlohmann::ordered_json;

// Returns the q-quantile (0..1) of `v` by nearest rank, or 0 for none.
double quantile(std::vector<double> v, double q) {
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

Json latencyFigures(const std::vector<double>& ms) {
    return {{"count", ms.size()},
            {"p50", quantile(ms, 0.5)},
            {"p95", quantile(ms, 0.95)},
            {"p99", quantile(ms, 0.99)},
            {"max", quantile(ms, 1.0)}};
}

// The bad inputs the malformed client cycles through, each one connection.
std::string malformedInput(std::size_t k, std::mt19937& random) {
    const auto frame = [](const std::string& payload) {
        const auto n = static_cast<std::uint32_t>(payload.size());
        std::string out{char(n >> 24), char(n >> 16), char(n >> 8), char(n)};
        return out + payload;
    };
    switch (k % 5) {
    case 0: { // random bytes
        std::string bytes(64, '\0');
        for (char& c : bytes)
            c = static_cast<char>(random() & 0xff);
        return bytes;
    }
    case 1:
        return frame("{not json");
    case 2:
        return std::string("\x7f\xff\xff\xff", 4) + "{}";
    case 3:
        return frame("{\"type\":\"status\",\"id\":1,\"x\":\"\xc3\x28\"}");
    default:
        return frame(serializeRequest(1, Hello{1, "malformed", Role::Observer, std::nullopt})) +
               frame("[1, 2]");
    }
}

} // namespace

LoadRun::LoadRun(LoadOptions options, QObject* parent)
    : QObject(parent), options_(std::move(options)), random_(options_.seed) {}

LoadRun::~LoadRun() = default;

void LoadRun::start() {
    clock_.start();
    startController();
    for (int i = 0; i < options_.observers; ++i) {
        observers_.push_back(std::make_unique<Observer>());
        startObserver(*observers_.back());
        scheduleReconnect(*observers_.back());
    }
    connect(&statusTimer_, &QTimer::timeout, this, &LoadRun::tickStatus);
    statusTimer_.start(static_cast<int>(options_.statusPeriodS * 1000));
    connect(&malformedTimer_, &QTimer::timeout, this, &LoadRun::sendMalformed);
    malformedTimer_.start(static_cast<int>(options_.malformedPeriodS * 1000));
    endTimer_.setSingleShot(true);
    connect(&endTimer_, &QTimer::timeout, this, &LoadRun::finish);
    endTimer_.start(static_cast<int>(options_.durationS * 1000));
}

void LoadRun::startController() {
    controller_ = std::make_unique<LoadConnection>(options_.host, options_.port, clock_);
    auto* c = controller_.get();
    const auto failed = [this](const std::string& what, const Reply& r) {
        if (r.ok)
            return false;
        failures_.push_back("controller: " + what + ": " + r.error->code + ": " + r.error->message);
        return true;
    };
    connect(c, &LoadConnection::connected, this, [this, c, failed] {
        std::optional<std::string> token;
        if (!options_.token.isEmpty())
            token = options_.token.toStdString();
        c->request(Hello{1, "waymark-load controller", Role::Controller, token},
                   [this, c, failed](const Reply& r) {
                       if (failed("hello", r))
                           return;
                       controllerGreeted_ = true;
                       c->request(LearnStart{"lights", std::nullopt}, [this, c, failed](auto& r2) {
                           if (!failed("learn.start", r2))
                               c->request(LearnTour{options_.tour},
                                          [failed](auto& r3) { failed("learn.tour", r3); });
                       });
                   });
    });
    connect(c, &LoadConnection::event, this, &LoadRun::controllerEvent);
    connect(c, &LoadConnection::closedByRobot, this, [this] {
        if (!ending_)
            failures_.push_back("the robot closed the controller's connection");
    });
    c->open();
}

void LoadRun::controllerEvent(const Event& e) {
    if (const auto* learn = std::get_if<LearnEvent>(&e); learn && learn->state == "tour-done") {
        controller_->request(LearnStop{}, [this](const Reply& r) {
            if (!r.ok) {
                failures_.push_back("controller: learn.stop: " + r.error->message);
                return;
            }
            controller_->request(MapGet{}, [this](const Reply& m) {
                if (!m.ok || !m.fields.contains("map") || m.fields["map"]["lights"].size() < 3) {
                    failures_.push_back("controller: map.get gave no map with three lights");
                    return;
                }
                map_ = m.fields["map"];
                learned_ = true;
                // After learning and a warm-up (every client connected, buffers grown): what
                // grows after that is the serving.
                QTimer::singleShot(static_cast<int>(warmupS() * 1000), this,
                                   [this] { rssStartKb_ = rssKb(); });
                nextMission();
            });
        });
    } else if (const auto* mission = std::get_if<MissionEvent>(&e);
               mission && mission->id == missionId_ && mission->state != MissionState::Running) {
        missionId_.clear();
        if (mission->state == MissionState::Done) {
            ++missionsDone_;
            missionSeconds_.push_back((clock_.nsecsElapsed() - missionStartNs_) / 1e9);
        } else {
            ++missionsFailed_;
        }
        if (!ending_)
            nextMission();
    }
}

void LoadRun::nextMission() {
    // From where the robot is to one of the last lights it learned, then back: a corridor it
    // has just driven.
    controller_->request(StatusRequest{}, [this](const Reply& r) {
        if (!r.ok || ending_)
            return;
        const StatusReply status = parseStatusReply(r.fields);
        const auto& lights = map_["lights"];
        const auto& light = lights[lights.size() - (target_ == 0 ? 3 : 1)];
        target_ = 1 - target_;
        const Json mission = {{"format", "waymark-mission"},
                              {"version", 1},
                              {"map_id", map_["map_id"]},
                              {"name", "load"},
                              {"steps", Json::array({{{"kind", "segment"},
                                                      {"from", {status.pose.x, status.pose.y}},
                                                      {"to", {light["x"], light["y"]}}}})}};
        const std::string text = mission.dump();
        controller_->request(MissionUpload{text, sha256Hex(text)}, [this](const Reply& up) {
            if (!up.ok) {
                ++missionsFailed_;
                failures_.push_back("controller: mission.upload: " + up.error->message);
                return;
            }
            const std::string id = parseMissionUploadReply(up.fields).mission_id;
            missionStartNs_ = clock_.nsecsElapsed();
            missionId_ = id;
            controller_->request(MissionStart{id}, [this](const Reply& st) {
                if (!st.ok) {
                    ++missionsFailed_;
                    missionId_.clear();
                    QTimer::singleShot(1000, this, &LoadRun::nextMission);
                }
            });
        });
    });
}

void LoadRun::startObserver(Observer& o) {
    if (!o.link) {
        o.link = std::make_unique<LoadConnection>(options_.host, options_.port, clock_);
        auto* link = o.link.get();
        connect(link, &LoadConnection::connected, this, [this, &o, link] {
            std::optional<std::string> token;
            if (!options_.token.isEmpty())
                token = options_.token.toStdString();
            link->request(Hello{1, "waymark-load observer", Role::Observer, token},
                          [this, &o, link](const Reply& r) {
                              if (!r.ok) {
                                  failures_.push_back("observer: hello: " + r.error->message);
                                  return;
                              }
                              link->request(TelemetrySubscribe{options_.telemetryHz},
                                            [this, &o](const Reply&) {
                                                o.subscribedNs = clock_.nsecsElapsed();
                                            });
                          });
        });
        connect(link, &LoadConnection::closedByRobot, this, [this, &o] {
            endSubscription(o);
            if (!ending_)
                QTimer::singleShot(500, this, [this, &o] { startObserver(o); });
        });
    }
    o.link->open();
}

void LoadRun::endSubscription(Observer& o) {
    if (o.subscribedNs >= 0)
        o.subscribedS += (clock_.nsecsElapsed() - o.subscribedNs) / 1e9;
    o.subscribedNs = -1;
}

void LoadRun::scheduleReconnect(Observer& o) {
    std::exponential_distribution<double> wait(1.0 / options_.reconnectMeanS);
    o.reconnect.setSingleShot(true);
    o.reconnect.disconnect();
    connect(&o.reconnect, &QTimer::timeout, this, [this, &o] {
        if (ending_)
            return;
        endSubscription(o);
        o.link->closeOnPurpose();
        ++o.reconnects;
        startObserver(o);
        scheduleReconnect(o);
    });
    o.reconnect.start(std::max(100, static_cast<int>(wait(random_) * 1000)));
}

void LoadRun::sendMalformed() {
    auto* socket = new QTcpSocket(this);
    const std::string bytes = malformedInput(malformedSent_++, random_);
    malformedOpen_.push_back({socket, clock_.nsecsElapsed()});
    connect(socket, &QTcpSocket::connected, socket,
            [socket, bytes] { socket->write(bytes.data(), static_cast<qint64>(bytes.size())); });
    connect(socket, &QTcpSocket::readyRead, socket, [socket] { socket->readAll(); });
    connect(socket, &QTcpSocket::disconnected, this, [this, socket] {
        ++malformedClosed_;
        std::erase_if(malformedOpen_, [socket](const auto& p) { return p.first == socket; });
        socket->deleteLater();
    });
    socket->connectToHost(options_.host, options_.port);
}

void LoadRun::tickStatus() {
    if (controllerGreeted_ && controller_->isOpen())
        controller_->request(StatusRequest{});
    for (auto& o : observers_)
        if (o->subscribedNs >= 0 && o->link->isOpen())
            o->link->request(StatusRequest{});
}

double LoadRun::warmupS() const {
    return std::min(60.0, options_.durationS / 4);
}

qint64 LoadRun::rssKb() const {
    if (options_.daemonPid <= 0)
        return 0;
    QFile f(QString("/proc/%1/status").arg(options_.daemonPid));
    if (!f.open(QIODevice::ReadOnly))
        return 0;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').front().toLongLong();
    return 0;
}

void LoadRun::finish() {
    ending_ = true;
    statusTimer_.stop();
    malformedTimer_.stop();
    for (auto& o : observers_) {
        o->reconnect.stop();
        endSubscription(*o);
        o->telemetryAtEnd = o->link->telemetry;
    }
    // Replies still on their way get a grace period, then count as lost.
    QTimer::singleShot(3000, this, &LoadRun::report);
}

void LoadRun::report() {
    const double elapsed = clock_.nsecsElapsed() / 1e9;
    std::vector<double> rates, observerMs;
    std::size_t sent = controller_->sent, answered = controller_->answered;
    std::size_t lost = controller_->lost + controller_->pending(), reconnects = 0, dropped = 0;
    for (const auto& o : observers_) {
        rates.push_back(o->subscribedS > 0 ? o->telemetryAtEnd / o->subscribedS : 0.0);
        observerMs.insert(observerMs.end(), o->link->latencies_ms.begin(),
                          o->link->latencies_ms.end());
        sent += o->link->sent;
        answered += o->link->answered;
        lost += o->link->lost + o->link->pending();
        reconnects += o->reconnects;
        dropped += o->link->unexpectedCloses;
    }
    const qint64 rssEnd = rssKb();
    const bool alive =
        options_.daemonPid <= 0 || ::kill(static_cast<pid_t>(options_.daemonPid), 0) == 0;
    std::size_t malformedStuck = 0;
    for (const auto& [socket, at] : malformedOpen_)
        if (clock_.nsecsElapsed() - at > 15'000'000'000LL) // hello timeout (10 s) and margin
            ++malformedStuck;

    const double minRate = rates.empty() ? 0.0 : *std::min_element(rates.begin(), rates.end());
    const double maxRate = rates.empty() ? 0.0 : *std::max_element(rates.begin(), rates.end());
    const double controllerMax = quantile(controller_->latencies_ms, 1.0);
    Json r;
    r["duration_s"] = elapsed;
    r["observers"] = options_.observers;
    r["telemetry_hz"] = {{"requested", options_.telemetryHz},
                         {"min", minRate},
                         {"median", quantile(rates, 0.5)},
                         {"max", maxRate}};
    r["reply_latency_ms"] = {{"controller", latencyFigures(controller_->latencies_ms)},
                             {"observers", latencyFigures(observerMs)}};
    // Requests left unanswered on a connection the run closed itself (a reconnect) are neither
    // answered nor lost.
    r["replies"] = {{"sent", sent},
                    {"answered", answered},
                    {"lost", lost},
                    {"abandoned_at_reconnect", sent - answered - lost}};
    r["missions"] = {{"completed", missionsDone_},
                     {"failed", missionsFailed_},
                     {"median_s", quantile(missionSeconds_, 0.5)}};
    r["reconnects"] = reconnects;
    r["dropped_by_robot"] = dropped;
    r["malformed"] = {{"sent", malformedSent_},
                      {"closed", malformedClosed_},
                      {"open_after_15_s", malformedStuck}};
    r["daemon"] = {
        {"alive", alive},
        {"rss_kb_start", rssStartKb_},
        {"rss_kb_end", rssEnd},
        {"rss_growth_pct", rssStartKb_ > 0 ? 100.0 * (rssEnd - rssStartKb_) / rssStartKb_ : 0.0}};

    if (!alive)
        failures_.push_back("the daemon died");
    if (lost > 0)
        failures_.push_back(std::to_string(lost) + " replies lost");
    if (dropped > 0)
        failures_.push_back("the robot closed " + std::to_string(dropped) +
                            " observer connections");
    if (controllerMax > options_.maxControllerLatencyMs)
        failures_.push_back("a controller reply took " + std::to_string(controllerMax) +
                            " ms, above " + std::to_string(options_.maxControllerLatencyMs));
    if (missionsDone_ == 0)
        failures_.push_back("no mission completed");
    if (malformedStuck > 0)
        failures_.push_back(std::to_string(malformedStuck) +
                            " malformed connections were still open after 15 s");
    if (minRate < (1 - options_.rateTolerance) * options_.telemetryHz ||
        maxRate > (1 + options_.rateTolerance) * options_.telemetryHz)
        failures_.push_back("an observer's telemetry rate left " +
                            std::to_string(options_.telemetryHz) + " Hz +- " +
                            std::to_string(100 * options_.rateTolerance) + " %");
    r["failures"] = failures_;
    emit finished(r);
}

} // namespace waymark::load
