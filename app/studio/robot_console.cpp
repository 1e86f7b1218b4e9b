#include "robot_console.hpp"

#include "wheel_guard.hpp"

#include "project_document.hpp"
#include "robot_link.hpp"

#include "base/input_error.hpp"
#include "base/json_file.hpp"
#include "base/sha256.hpp"
#include "markers/marker_map_io.hpp"
#include "markers/marker_mission.hpp"
#include "protocol/learn_events.hpp"
#include "route/route.hpp"
#include "topo/topo_map_io.hpp"
#include "topo/topo_mission.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

namespace waymark::studio {

using namespace waymark::protocol;

namespace {
constexpr double kTeleopSpeed = 0.4; // m/s
constexpr double kTeleopTurn = 0.6;  // rad/s
} // namespace

RobotConsole::RobotConsole(RobotLink* link, ProjectDocument* doc, QWidget* parent)
    : QWidget(parent), link_(link), doc_(doc), teleopTimer_(new QTimer(this)) {
    setFocusPolicy(Qt::StrongFocus);
    auto* layout = new QVBoxLayout(this);

    auto* connection = new QGroupBox(tr("Connection"));
    auto* form = new QFormLayout(connection);
    host_ = new QLineEdit(QStringLiteral("127.0.0.1"));
    port_ = new QSpinBox;
    port_->setRange(1, 65535);
    port_->setValue(7600);
    WheelGuard::install(port_);
    token_ = new QLineEdit;
    token_->setEchoMode(QLineEdit::Password);
    token_->setPlaceholderText(tr("none on loopback"));
    form->addRow(tr("Host"), host_);
    form->addRow(tr("Port"), port_);
    form->addRow(tr("Token"), token_);
    tls_ = new QCheckBox(tr("TLS (pin the robot's certificate)"));
    tls_->setObjectName(QStringLiteral("tlsCheck"));
    tls_->setToolTip(tr("Encrypt the connection; the first time, compare the robot's certificate "
                        "fingerprint with the one waymarkd logs, then it is remembered"));
    form->addRow(QString(), tls_);
    auto* buttons = new QHBoxLayout;
    connect_ = new QPushButton(tr("Connect"));
    disconnect_ = new QPushButton(tr("Disconnect"));
    buttons->addWidget(connect_);
    buttons->addWidget(disconnect_);
    form->addRow(buttons);
    layout->addWidget(connection);

    auto* learning = new QGroupBox(tr("Learning"));
    auto* lg = new QGridLayout(learning);
    learnStart_ = new QPushButton(tr("Start learning"));
    learnStop_ = new QPushButton(tr("Stop and fetch map"));
    modality_ = new QComboBox;
    WheelGuard::install(modality_);
    modality_->addItem(tr("Ceiling lights"), QStringLiteral("lights"));
    modality_->addItem(tr("DataMatrix codes"), QStringLiteral("markers"));
    modality_->addItem(tr("Corridor junctions (topological)"), QStringLiteral("topo"));
    autoLearn_ = new QCheckBox(tr("The robot chooses its points"));
    autoLearn_->setObjectName(QStringLiteral("autoLearnCheck"));
    autoLearn_->setToolTip(tr("Markers: the robot explores on its own, stops where it reads "
                              "codes and says when no place is left (learn.start mode auto)"));
    autoLearn_->setEnabled(false);
    crossing_ = new QLineEdit;
    crossing_->setPlaceholderText(tr("crossing label"));
    mark_ = new QPushButton(tr("Mark crossing"));
    lg->addWidget(modality_, 0, 0, 1, 2);
    lg->addWidget(autoLearn_, 1, 0, 1, 2);
    lg->addWidget(learnStart_, 2, 0);
    lg->addWidget(learnStop_, 2, 1);
    lg->addWidget(crossing_, 3, 0);
    lg->addWidget(mark_, 3, 1);
    auto* hint = new QLabel(tr("Teleop: click here, then drive with the arrow keys."));
    hint->setWordWrap(true);
    lg->addWidget(hint, 4, 0, 1, 2);
    // Markers learning marks observation points (a head sweep where the robot stands), not
    // crossings: the same field and button, relabelled.
    connect(modality_, &QComboBox::currentIndexChanged, this, [this] {
        const bool markers = modality_->currentData().toString() == QLatin1String("markers");
        crossing_->setPlaceholderText(markers ? tr("observation point (empty: automatic)")
                                              : tr("crossing label"));
        mark_->setText(markers ? tr("Mark observation point") : tr("Mark crossing"));
        autoLearn_->setEnabled(markers);
        if (!markers)
            autoLearn_->setChecked(false);
    });
    // Learning on its own, the robot says when it is done.
    connect(link_, &RobotLink::learnEventReceived, this, [this](const LearnEvent& e) {
        std::optional<protocol::MarkersExplored> explored;
        try {
            explored = protocol::markersExplored(e);
        } catch (const InputError& err) {
            emit message(tr("The robot's exploration report is unreadable: %1")
                             .arg(QString::fromStdString(err.what())));
            return;
        }
        if (!explored)
            return;
        emit message(tr("The robot explored on its own: %1 observation points, %2 codes. Stop "
                        "and fetch the map.")
                         .arg(explored->observation_points)
                         .arg(explored->codes));
    });
    layout->addWidget(learning);

    auto* mission = new QGroupBox(tr("Mission"));
    auto* mg = new QGridLayout(mission);
    setPose_ = new QPushButton(tr("Robot is at route start"));
    setPose_->setToolTip(tr("Tell the robot its pose is the start of the converted mission"));
    upload_ = new QPushButton(tr("Upload"));
    start_ = new QPushButton(tr("Start"));
    pause_ = new QPushButton(tr("Pause"));
    resume_ = new QPushButton(tr("Resume"));
    abort_ = new QPushButton(tr("Abort"));
    mg->addWidget(setPose_, 0, 0, 1, 3);
    mg->addWidget(upload_, 1, 0);
    mg->addWidget(start_, 1, 1);
    mg->addWidget(pause_, 2, 0);
    mg->addWidget(resume_, 2, 1);
    mg->addWidget(abort_, 2, 2);
    // What the robot says it stored (mission.get), checked against what was sent.
    readBack_ = new QLabel;
    readBack_->setObjectName(QStringLiteral("readBackLabel"));
    readBack_->setWordWrap(true);
    mg->addWidget(readBack_, 3, 0, 1, 3);
    layout->addWidget(mission);
    layout->addStretch(1);

    connect(connect_, &QPushButton::clicked, this, [this] {
        link_->connectToRobot(host_->text(), static_cast<quint16>(port_->value()), token_->text(),
                              Role::Controller, tls_->isChecked());
    });
    link_->setTrustPrompt([this](const QString& address, const QString& fingerprint) {
        return askTrust(address, fingerprint);
    });
    connect(disconnect_, &QPushButton::clicked, link_, &RobotLink::disconnectFromRobot);
    connect(learnStart_, &QPushButton::clicked, this, [this] {
        LearnStart start{modality_->currentData().toString().toStdString()};
        if (autoLearn_->isChecked())
            start.mode = "auto";
        link_->send(start);
    });
    connect(learnStop_, &QPushButton::clicked, this, [this] {
        link_->send(LearnStop{}, [this](const Reply& r) {
            if (!r.ok)
                return;
            link_->send(MapGet{}, [this](const Reply& m) {
                if (!m.ok)
                    return;
                try {
                    const MapGetReply reply = parseMapGetReply(m.fields);
                    if (reply.marker_map.is_object()) {
                        emit markerMapReceived(parseMarkerMap(reply.marker_map, "map.get"));
                        emit message(tr("Marker map received."));
                        return;
                    }
                    if (reply.topo_map.is_object()) {
                        std::string id;
                        TopoMap topo = parseTopoMap(reply.topo_map, "map.get", id);
                        emit topoMapReceived(topo, QString::fromStdString(id));
                        emit message(tr("Topological map received."));
                        return;
                    }
                    doc_->setLearnedMap(parseRobotMap(reply.map, "map.get"));
                    emit message(tr("Robot map received."));
                } catch (const std::exception& e) {
                    emit message(QString::fromUtf8(e.what()));
                }
            });
        });
    });
    connect(mark_, &QPushButton::clicked, this, [this] {
        const QString text = crossing_->text().trimmed();
        LearnMark mark;
        if (modality_->currentData().toString() == QLatin1String("markers")) {
            if (!text.isEmpty())
                mark.observation_point = text.toStdString();
            emit message(tr("Head sweep at the observation point…"));
            link_->send(mark, [this](const Reply& r) {
                if (r.ok)
                    emit message(tr("Observation point %1 mapped: %2 codes.")
                                     .arg(QString::fromStdString(
                                         parseLearnMarkReply(r.fields).observation_point))
                                     .arg(parseLearnMarkReply(r.fields).codes.size()));
            });
            return;
        }
        if (text.isEmpty())
            return;
        mark.crossing = text.toStdString();
        link_->send(mark);
    });
    connect(setPose_, &QPushButton::clicked, this, &RobotConsole::setPoseToStart);
    connect(upload_, &QPushButton::clicked, this, &RobotConsole::uploadMission);
    connect(start_, &QPushButton::clicked, this, [this] {
        if (!missionId_.isEmpty())
            link_->send(MissionStart{missionId_.toStdString()});
    });
    connect(pause_, &QPushButton::clicked, this, [this] { link_->send(MissionPause{}); });
    connect(resume_, &QPushButton::clicked, this, [this] { link_->send(MissionResume{}); });
    connect(abort_, &QPushButton::clicked, this, [this] { link_->send(MissionAbort{}); });
    connect(link_, &RobotLink::stateChanged, this, &RobotConsole::updateEnabled);
    connect(link_, &RobotLink::telemetryReceived, this,
            [this](const TelemetryEvent& t) { lastHeading_ = t.pose.theta; });
    connect(link_, &RobotLink::disconnected, this, [this] { lastHeading_.reset(); });
    connect(doc_, &ProjectDocument::missionChanged, this, &RobotConsole::updateEnabled);
    teleopTimer_->setInterval(200); // the robot stops without a teleop for 0.5 s
    connect(teleopTimer_, &QTimer::timeout, this, &RobotConsole::sendTeleop);
    updateEnabled();
}

void RobotConsole::setEndpoint(const QString& host, quint16 port) {
    host_->setText(host);
    port_->setValue(port);
}

void RobotConsole::connectTo(const QString& host, quint16 port, bool tls, const QString& token) {
    setEndpoint(host, port);
    tls_->setChecked(tls);
    if (!token.isEmpty())
        token_->setText(token);
    if (link_->state() != RobotLink::State::Disconnected)
        link_->disconnectFromRobot();
    link_->connectToRobot(host, port, token_->text(), Role::Controller, tls);
}

void RobotConsole::updateEnabled() {
    const bool on = link_->state() == RobotLink::State::Connected;
    const bool idle = link_->state() == RobotLink::State::Disconnected;
    connect_->setEnabled(idle);
    disconnect_->setEnabled(!idle);
    for (QPushButton* b : {learnStart_, learnStop_, mark_, start_, pause_, resume_, abort_})
        b->setEnabled(on);
    upload_->setEnabled(on && doc_->mission().has_value());
    setPose_->setEnabled(on && doc_->mission().has_value());
    start_->setEnabled(on && !missionId_.isEmpty());
}

void RobotConsole::uploadMission() {
    if (!doc_->mission())
        return;
    const std::string text = missionToJson(*doc_->mission()).dump();
    upload(text, [](const nlohmann::ordered_json& j) {
        return missionToJson(parseMission(j, "mission.get")).dump();
    });
}

void RobotConsole::uploadMarkerMission(int globalMapId, const Eigen::Vector2d& destination) {
    MarkerMission mission;
    mission.name = "studio";
    mission.global_map = globalMapId;
    mission.destination = destination;
    upload(markerMissionToJson(mission).dump(), [](const nlohmann::ordered_json& j) {
        return markerMissionToJson(parseMarkerMission(j, "mission.get")).dump();
    });
}

void RobotConsole::uploadTopoMission(const QString& mapId, const QString& node,
                                     const QString& toward, double distance) {
    TopoMission mission;
    mission.map_id = mapId.toStdString();
    mission.destination = TopoPlace{node.toStdString(), toward.toStdString(), distance};
    upload(topoMissionToJson(mission).dump(), [](const nlohmann::ordered_json& j) {
        return topoMissionToJson(parseTopoMission(j, "mission.get")).dump();
    });
    startWhenVerified_ = uploadSeq_; // "send the robot here" means go, once it is verified
}

void RobotConsole::upload(const std::string& text, const Canonical& canonical) {
    missionId_.clear(); // until the new one is verified, Start has nothing to start
    updateEnabled();
    setReadBack(tr("Uploading…"), QString());
    // Replies of an older upload still in flight must not verify (or fail) this one.
    const quint64 seq = ++uploadSeq_;
    link_->send(MissionUpload{text, sha256Hex(text)}, [this, text, canonical, seq](const Reply& r) {
        if (seq != uploadSeq_)
            return;
        if (!r.ok) {
            setReadBack(tr("Upload refused: %1").arg(QString::fromStdString(r.error->message)),
                        QStringLiteral("#c62828"));
            return;
        }
        QString id;
        try {
            id = QString::fromStdString(parseMissionUploadReply(r.fields).mission_id);
        } catch (const std::exception& e) {
            emit error(QString::fromUtf8(e.what()));
            return;
        }
        readBack(id, canonical(parseOrderedJsonText(text, "the uploaded mission")), canonical, seq);
    });
}

void RobotConsole::readBack(const QString& id, const std::string& sent, const Canonical& canonical,
                            quint64 seq) {
    setReadBack(tr("Mission %1 uploaded; reading it back…").arg(id), QString());
    link_->send(MissionGet{id.toStdString()}, [this, id, sent, canonical, seq](const Reply& r) {
        if (seq != uploadSeq_)
            return; // a newer upload is being verified
        QString problem;
        if (!r.ok) {
            problem = QString::fromStdString(r.error->message);
        } else {
            try {
                const MissionGetReply got = parseMissionGetReply(r.fields);
                if (sha256Hex(got.mission_json) !=
                    QString::fromStdString(got.sha256).toLower().toStdString())
                    problem = tr("the read-back digest is not that of the read-back text");
                else if (canonical(parseOrderedJsonText(got.mission_json, "mission.get")) != sent)
                    problem = tr("the robot stored a different mission than the one sent");
            } catch (const std::exception& e) {
                problem = QString::fromUtf8(e.what());
            }
        }
        if (!problem.isEmpty()) {
            const QString text = tr("Mission %1 NOT verified: %2").arg(id, problem);
            setReadBack(QStringLiteral("✘ ") + text, QStringLiteral("#c62828"));
            emit error(text);
            return;
        }
        missionId_ = id;
        setReadBack(tr("✔ Mission %1 verified: the robot holds what was sent").arg(id),
                    QStringLiteral("#2e7d32"));
        if (startWhenVerified_ == seq) {
            link_->send(MissionStart{id.toStdString()}, [this, id](const Reply& s) {
                if (!s.ok)
                    emit error(tr("Mission %1 verified but not started: %2")
                                   .arg(id, QString::fromStdString(s.error->message)));
                else
                    emit message(tr("Mission %1 verified and started.").arg(id));
            });
        } else {
            emit message(tr("Mission %1 uploaded and verified; press Start.").arg(id));
        }
        updateEnabled();
    });
}

void RobotConsole::setReadBack(const QString& text, const QString& colour) {
    readBack_->setText(text);
    readBack_->setStyleSheet(
        colour.isEmpty() ? QString() : QStringLiteral("color: %1; font-weight: bold;").arg(colour));
}

void RobotConsole::setPoseToStart() {
    if (!doc_->mission())
        return;
    for (const auto& step : doc_->mission()->steps)
        if (const auto* s = std::get_if<SegmentStep>(&step)) {
            // The operator vouches for the position; the robot's own heading estimate (its
            // odometry since learning) is kept when there is one: a robot standing at the start
            // facing away from the route would otherwise be told a heading off by pi, which no
            // light can correct (tubes are symmetric).
            const Eigen::Vector2d d = s->to - s->from;
            const double heading = lastHeading_ ? *lastHeading_ : std::atan2(d.y(), d.x());
            link_->send(PoseSet{s->from.x(), s->from.y(), heading});
            return;
        }
}

void RobotConsole::keyPressEvent(QKeyEvent* event) {
    if (event->isAutoRepeat())
        return;
    switch (event->key()) {
    case Qt::Key_Up:
        v_ = kTeleopSpeed;
        break;
    case Qt::Key_Down:
        v_ = -kTeleopSpeed;
        break;
    case Qt::Key_Left:
        w_ = kTeleopTurn;
        break;
    case Qt::Key_Right:
        w_ = -kTeleopTurn;
        break;
    default:
        QWidget::keyPressEvent(event);
        return;
    }
    sendTeleop();
    teleopTimer_->start();
}

void RobotConsole::keyReleaseEvent(QKeyEvent* event) {
    if (event->isAutoRepeat())
        return;
    switch (event->key()) {
    case Qt::Key_Up:
    case Qt::Key_Down:
        v_ = 0;
        break;
    case Qt::Key_Left:
    case Qt::Key_Right:
        w_ = 0;
        break;
    default:
        QWidget::keyReleaseEvent(event);
        return;
    }
    if (v_ == 0 && w_ == 0)
        stopTeleop();
}

void RobotConsole::focusOutEvent(QFocusEvent* event) {
    QWidget::focusOutEvent(event);
    if (teleopTimer_->isActive())
        stopTeleop();
}

void RobotConsole::sendTeleop() {
    link_->send(Teleop{v_, w_});
}

void RobotConsole::stopTeleop() {
    teleopTimer_->stop();
    v_ = w_ = 0;
    link_->send(Teleop{0, 0});
}

bool RobotConsole::askTrust(const QString& address, const QString& fingerprint) {
    QMessageBox box(QMessageBox::Question, tr("Unknown robot"),
                    tr("The robot %1 is not in your list of known robots.").arg(address),
                    QMessageBox::Yes | QMessageBox::No, this);
    box.setObjectName(QStringLiteral("trustRobotBox"));
    box.setInformativeText(
        tr("Its certificate's SHA-256 fingerprint is\n%1\n\nCompare it with the one the robot "
           "shows (waymarkd logs it when it starts). Trust this robot and remember it?")
            .arg(fingerprint.left(47) + "\n" + fingerprint.mid(48))); // 16 pairs a line
    box.setDefaultButton(QMessageBox::No);
    return box.exec() == QMessageBox::Yes;
}

} // namespace waymark::studio
