#include "demo_session.hpp"

#include "topo/topo_map_io.hpp"

#include "robot_link.hpp"

#include "child_process.hpp"

#include "base/input_error.hpp"
#include "protocol/learn_events.hpp"
#include "sim/corridor_graph.hpp"
#include "sim/scenario.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>

#include <cmath>

#ifndef WAYMARK_RESOURCE_DIR
#define WAYMARK_RESOURCE_DIR ""
#endif
#ifndef WAYMARK_INSTALL_DATA_DIR
#define WAYMARK_INSTALL_DATA_DIR "/usr/share/waymark"
#endif

namespace waymark::studio {

using namespace waymark::protocol;

DemoSession::DemoSession(RobotLink* link, QObject* parent) : QObject(parent), link_(link) {}

DemoSession::~DemoSession() {
    // Ending the robot here is no failure to report: the window listening may be half gone.
    finished_ = true;
    if (process_) {
        process_->disconnect(this);
        if (process_->state() != QProcess::NotRunning) {
            process_->terminate(); // the daemon stops its robot and closes its socket
            if (!process_->waitForFinished(3000)) {
                process_->kill();
                process_->waitForFinished(3000);
            }
        }
    }
    delete tmp_;
}

QString DemoSession::findDaemon() {
    const QString env = qEnvironmentVariable("WAYMARKD");
    if (!env.isEmpty() && QFileInfo(env).isExecutable())
        return env;
    const QString dir = QCoreApplication::applicationDirPath();
    for (const QString& candidate : {dir + "/waymarkd", dir + "/../robotd/waymarkd"})
        if (QFileInfo(candidate).isExecutable())
            return QFileInfo(candidate).canonicalFilePath();
    return QStandardPaths::findExecutable(QStringLiteral("waymarkd"));
}

QString DemoSession::resourceDir() {
    const QString env = qEnvironmentVariable("WAYMARK_RESOURCE_DIR");
    if (!env.isEmpty() && QDir(env).exists())
        return env;
    // Installed first: a packaged studio must not read the tree it was built from.
    const QString installed = QCoreApplication::applicationDirPath() + "/../share/waymark";
    if (QDir(installed + "/scenarios").exists())
        return QDir(installed).canonicalPath();
    const QString source = QStringLiteral(WAYMARK_RESOURCE_DIR);
    if (!source.isEmpty() && QDir(source).exists())
        return source;
    return QStringLiteral(WAYMARK_INSTALL_DATA_DIR);
}

bool DemoSession::start(const QString& scenarioPath, double speed, QString* error) {
    try {
        const Scenario scenario = loadScenario(scenarioPath.toStdString());
        topo_ = scenario.topo.has_value();
        if (topo_) {
            tourLength_ = scenario.topo->max_distance_m; // the exploration's limit
        } else {
            tour_ = scenario.learn.tour;
            const auto walk = expandWalk(scenario.world, tour_);
            for (size_t i = 1; i < walk.size(); ++i)
                tourLength_ += edgeLength(scenario.world, walk[i - 1], walk[i]);
        }
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return false;
    }
    const QString daemon = findDaemon();
    if (daemon.isEmpty()) {
        if (error)
            *error = tr("waymarkd not found (looked next to waymark, in ../robotd and on PATH; "
                        "set WAYMARKD to its path)");
        return false;
    }
    tmp_ = new QTemporaryDir;
    const QString portFile = tmp_->filePath(QStringLiteral("port"));
    process_ = new QProcess(this);
    process_->setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process_->setStandardOutputFile(QProcess::nullDevice());
    connect(process_, &QProcess::finished, this, [this](int code, QProcess::ExitStatus) {
        if (!finished_)
            fail(tr("the simulated robot stopped (exit status %1)").arg(code));
    });
    // The simulated robot never outlives the studio, even one killed with SIGKILL.
    app::endWithParent(*process_);
    process_->start(daemon, {QStringLiteral("--sim"), scenarioPath, QStringLiteral("--listen"),
                             QStringLiteral("127.0.0.1:0"), QStringLiteral("--port-file"), portFile,
                             QStringLiteral("--speed"), QString::number(speed)});
    if (!process_->waitForStarted(5000)) {
        if (error)
            *error = tr("cannot start %1: %2").arg(daemon, process_->errorString());
        return false;
    }
    emit progress(0, tr("Starting the simulated robot…"));
    poll_ = new QTimer(this);
    poll_->setInterval(100);
    connect(poll_, &QTimer::timeout, this, &DemoSession::pollPortFile);
    poll_->start();
    connect(link_, &RobotLink::connected, this, &DemoSession::onConnected);
    connect(link_, &RobotLink::telemetryReceived, this, [this](const TelemetryEvent& e) {
        if (!learning_)
            return;
        if (haveLast_)
            driven_ += std::hypot(e.pose.x - lastX_, e.pose.y - lastY_);
        lastX_ = e.pose.x, lastY_ = e.pose.y, haveLast_ = true;
        const int percent =
            tourLength_ > 0 ? static_cast<int>(std::min(99.0, 100.0 * driven_ / tourLength_)) : 0;
        if (topo_)
            emit progress(percent, tr("Exploring: %1 m driven, %2 junctions reached (at most %3 m)")
                                       .arg(static_cast<int>(driven_))
                                       .arg(junctions_)
                                       .arg(static_cast<int>(tourLength_)));
        else
            emit progress(percent, tr("Learning the map: %1 of %2 m driven")
                                       .arg(static_cast<int>(driven_))
                                       .arg(static_cast<int>(tourLength_)));
    });
    connect(link_, &RobotLink::learnEventReceived, this, [this](const LearnEvent& e) {
        if (learning_ && topo_) {
            if (e.state == protocol::LearnedJunction::kState)
                ++junctions_;
            if (e.state == protocol::kLearnExplored || e.state == protocol::kLearnExplorationLimit)
                fetchTopoMap();
            return;
        }
        if (!learning_ || e.state != protocol::kLearnTourDone)
            return;
        stopAndFetch(tr("Tour done; building the robot map…"), [this](const MapGetReply& reply) {
            map_ = parseRobotMap(reply.map, "map.get");
            finished_ = true;
            emit progress(100, tr("Map learned: %1 light records").arg(map_.lights.size()));
            emit mapLearned();
        });
    });
    return true;
}

void DemoSession::pollPortFile() {
    QFile f(tmp_->filePath(QStringLiteral("port")));
    if (++attempts_ > 300) {
        poll_->stop();
        return fail(tr("the simulated robot did not start listening"));
    }
    if (!f.open(QIODevice::ReadOnly))
        return;
    bool ok = false;
    const int port = QString::fromUtf8(f.readAll()).trimmed().toInt(&ok);
    if (!ok || port <= 0)
        return;
    poll_->stop();
    port_ = static_cast<quint16>(port);
    emit progress(0, tr("Connecting to the simulated robot on port %1…").arg(port_));
    link_->connectToRobot(QStringLiteral("127.0.0.1"), port_);
}

void DemoSession::stopAndFetch(const QString& text,
                               const std::function<void(const MapGetReply&)>& use) {
    learning_ = false;
    emit progress(99, text);
    link_->send(LearnStop{}, [this, use](const Reply& r) {
        if (!r.ok)
            return fail(tr("learning failed: %1").arg(QString::fromStdString(r.error->message)));
        link_->send(MapGet{}, [this, use](const Reply& m) {
            if (!m.ok)
                return fail(
                    tr("cannot fetch the map: %1").arg(QString::fromStdString(m.error->message)));
            try {
                use(parseMapGetReply(m.fields));
            } catch (const std::exception& ex) {
                fail(QString::fromUtf8(ex.what()));
            }
        });
    });
}

void DemoSession::fetchTopoMap() {
    stopAndFetch(tr("Explored; fetching the topological map…"), [this](const MapGetReply& reply) {
        if (!reply.topo_map.is_object())
            return fail(tr("the robot returned no topological map"));
        std::string id;
        const TopoMap map = parseTopoMap(reply.topo_map, "map.get", id);
        finished_ = true;
        emit progress(100, tr("Explored: %1 junctions").arg(map.nodes.size()));
        emit topoMapLearned(map, QString::fromStdString(id));
    });
}

void DemoSession::onConnected() {
    disconnect(link_, &RobotLink::connected, this, &DemoSession::onConnected);
    link_->send(TelemetrySubscribe{5.0});
    // A topological robot explores on its own; a lights robot is driven along the tour.
    link_->send(LearnStart{topo_ ? "topo" : "lights"}, [this](const Reply& r) {
        if (!r.ok)
            return fail(
                tr("learn.start refused: %1").arg(QString::fromStdString(r.error->message)));
        learning_ = true;
        emit progress(0, topo_ ? tr("Exploring…") : tr("Learning the map…"));
    });
    if (topo_)
        return;
    link_->send(LearnTour{tour_}, [this](const Reply& r) {
        if (!r.ok)
            fail(tr("learn.tour refused: %1").arg(QString::fromStdString(r.error->message)));
    });
}

void DemoSession::fail(const QString& message) {
    if (finished_)
        return;
    finished_ = true;
    learning_ = false;
    emit failed(message);
}

} // namespace waymark::studio
