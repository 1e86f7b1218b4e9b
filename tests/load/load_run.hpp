#pragma once

#include "load_connection.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <nlohmann/json.hpp>

#include <memory>
#include <random>
#include <vector>

namespace waymark::load {

// What a load run does (waymark-load --help).
struct LoadOptions {
    QString host = "127.0.0.1";
    quint16 port = 0;
    QString token;
    qint64 daemonPid = 0;          // for its resident memory; 0: not measured
    std::vector<std::string> tour; // the scenario's learning tour (lights)
    int observers = 50;
    double durationS = 60;
    double telemetryHz = 10;
    double reconnectMeanS = 20;    // mean time between an observer's reconnects (exponential)
    double statusPeriodS = 0.5;    // each client asks status this often (reply latency)
    double malformedPeriodS = 0.5; // the malformed client sends one bad input this often
    double maxControllerLatencyMs = 2000;
    double rateTolerance = 0.05; // every observer's telemetry rate within this of telemetryHz
    unsigned seed = 1;
};

// One load run against a waymarkd: a controller that learns the tour once and then drives
// missions back to back, N observers subscribed to telemetry that reconnect at random, and a
// client that sends malformed input. finished() carries the report (docs/testing.md "Soak").
class LoadRun : public QObject {
    Q_OBJECT
  public:
    explicit LoadRun(LoadOptions options, QObject* parent = nullptr);
    ~LoadRun() override;
    void start();

  signals:
    // `report` holds the figures and `failures` the checks that failed (empty: passed).
    void finished(const nlohmann::ordered_json& report);

  private:
    struct Observer {
        std::unique_ptr<LoadConnection> link;
        QTimer reconnect;
        qint64 subscribedNs = -1;       // when the current subscription began, -1: none
        double subscribedS = 0;         // seconds subscribed in all
        std::size_t telemetryAtEnd = 0; // events counted when the run ended (not in the grace)
        std::size_t reconnects = 0;
    };

    void startController();
    void controllerEvent(const protocol::Event& e);
    void nextMission();
    void startObserver(Observer& o);
    void endSubscription(Observer& o);
    void scheduleReconnect(Observer& o);
    void sendMalformed();
    void tickStatus();
    void finish();
    void report();
    qint64 rssKb() const;
    // Seconds after learning before the daemon's memory is first read.
    double warmupS() const;

    LoadOptions options_;
    QElapsedTimer clock_;
    std::mt19937 random_;
    std::unique_ptr<LoadConnection> controller_;
    std::vector<std::unique_ptr<Observer>> observers_;
    QTimer statusTimer_, malformedTimer_, endTimer_;
    nlohmann::ordered_json map_;
    bool controllerGreeted_ = false, learned_ = false, ending_ = false;
    std::string missionId_;
    int target_ = 0; // which of the two lights the next mission drives to
    std::size_t missionsDone_ = 0, missionsFailed_ = 0;
    std::vector<double> missionSeconds_;
    qint64 missionStartNs_ = 0;
    std::size_t malformedSent_ = 0, malformedClosed_ = 0;
    std::vector<std::pair<QTcpSocket*, qint64>> malformedOpen_; // with when it connected
    qint64 rssStartKb_ = 0;
    std::vector<std::string> failures_;
};

} // namespace waymark::load
