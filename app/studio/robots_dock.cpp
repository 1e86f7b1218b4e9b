#include "robots_dock.hpp"

#include "project_document.hpp"
#include "robot_link.hpp"
#include "state_names.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace waymark::studio {

using namespace waymark::protocol;

struct RobotsDock::Watched {
    ProjectRobot robot;
    RobotLink* link = nullptr;
    QString linkText;
    std::optional<TelemetryEvent> telemetry;
    std::optional<std::string> mapId;
};

RobotsDock::RobotsDock(ProjectDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    name_ = new QLineEdit;
    name_->setObjectName(QStringLiteral("robotName"));
    name_->setPlaceholderText(tr("name"));
    address_ = new QLineEdit;
    address_->setObjectName(QStringLiteral("robotAddress"));
    address_->setPlaceholderText(tr("host:port, e.g. 127.0.0.1:7600"));
    token_ = new QLineEdit;
    token_->setObjectName(QStringLiteral("robotToken"));
    token_->setEchoMode(QLineEdit::Password);
    token_->setPlaceholderText(tr("token (not saved)"));
    token_->setToolTip(tr("The robot's token, when it requires one: kept until the studio "
                          "closes, never written to the project"));
    add_ = new QPushButton(tr("Add"));
    add_->setObjectName(QStringLiteral("addRobot"));
    remove_ = new QPushButton(tr("Remove"));
    remove_->setObjectName(QStringLiteral("removeRobot"));
    drive_ = new QPushButton(tr("Drive this robot"));
    drive_->setObjectName(QStringLiteral("driveRobot"));
    drive_->setToolTip(tr("Connect the robot console to the selected robot as its controller: "
                          "missions go to it"));
    table_ = new QTableWidget(0, ColumnCount);
    table_->setObjectName(QStringLiteral("robotsTable"));
    table_->setHorizontalHeaderLabels(
        {tr("Robot"), tr("Address"), tr("Link"), tr("State"), tr("Position"), tr("Mission")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);

    auto* form = new QHBoxLayout;
    form->addWidget(name_, 1);
    form->addWidget(address_, 2);
    form->addWidget(token_, 1);
    form->addWidget(add_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(drive_);
    buttons->addWidget(remove_);
    buttons->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(table_, 1);
    layout->addLayout(buttons);

    connect(add_, &QPushButton::clicked, this, &RobotsDock::addFromForm);
    connect(address_, &QLineEdit::returnPressed, this, &RobotsDock::addFromForm);
    connect(remove_, &QPushButton::clicked, this, [this] {
        const int row = table_->currentRow();
        if (row >= 0)
            doc_->removeRobot(row);
    });
    connect(drive_, &QPushButton::clicked, this, [this] {
        const int row = table_->currentRow();
        if (row < 0 || row >= int(watched_.size()))
            return;
        const ProjectRobot& r = watched_[size_t(row)]->robot;
        const auto t = tokens_.find(r.name);
        emit driveRequested(QString::fromStdString(r.host), quint16(r.port), r.tls,
                            t == tokens_.end() ? QString() : t->second);
    });
    connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
        const bool any = table_->currentRow() >= 0;
        remove_->setEnabled(any);
        drive_->setEnabled(any);
    });
    remove_->setEnabled(false);
    drive_->setEnabled(false);
    connect(doc_, &ProjectDocument::robotsChanged, this, &RobotsDock::syncWithDocument);
    connect(doc_, &ProjectDocument::mapsChanged, this, [this] {
        for (int r = 0; r < int(watched_.size()); ++r)
            refreshRow(r);
        emitPoses();
    });
    retry_.setInterval(2000);
    connect(&retry_, &QTimer::timeout, this, [this] {
        for (auto& w : watched_)
            if (w->link->state() == RobotLink::State::Disconnected)
                connectWatched(*w);
    });
    retry_.start();
    poll_.setInterval(3000);
    connect(&poll_, &QTimer::timeout, this, [this] {
        for (auto& w : watched_)
            if (w->link->state() == RobotLink::State::Connected) {
                Watched* p = w.get();
                w->link->send(StatusRequest{}, [this, p](const Reply& r) {
                    if (r.ok)
                        p->mapId = parseStatusReply(r.fields).map_id;
                });
            }
    });
    poll_.start();
    syncWithDocument();
}

RobotsDock::~RobotsDock() = default;

RobotLink* RobotsDock::linkOf(int row) const {
    return row >= 0 && row < int(watched_.size()) ? watched_[size_t(row)]->link : nullptr;
}

void RobotsDock::addFromForm() {
    const QString name = name_->text().trimmed();
    const QString address = address_->text().trimmed();
    const int colon = address.lastIndexOf(':');
    bool ok = false;
    const int port = colon > 0 ? address.mid(colon + 1).toInt(&ok) : 0;
    if (name.isEmpty() || !ok || port < 1 || port > 65535) {
        address_->setToolTip(tr("Give a name and HOST:PORT"));
        return;
    }
    for (const auto& w : watched_)
        if (w->robot.name == name.toStdString()) {
            name_->setToolTip(tr("A robot of this name is listed already"));
            return;
        }
    if (!token_->text().isEmpty())
        tokens_[name.toStdString()] = token_->text();
    doc_->addRobot(
        ProjectRobot{name.toStdString(), address.left(colon).toStdString(), port, false});
    name_->clear();
    address_->clear();
    token_->clear();
}

void RobotsDock::connectWatched(Watched& w) {
    const auto t = tokens_.find(w.robot.name);
    w.link->connectToRobot(QString::fromStdString(w.robot.host), quint16(w.robot.port),
                           t == tokens_.end() ? QString() : t->second, Role::Observer, w.robot.tls);
}

void RobotsDock::syncWithDocument() {
    const auto& robots = doc_->robots();
    // Keep the links of robots still listed (same name and address), end the others.
    std::vector<std::unique_ptr<Watched>> next;
    for (const auto& r : robots) {
        auto it = std::find_if(watched_.begin(), watched_.end(),
                               [&](const auto& w) { return w && w->robot == r; });
        if (it != watched_.end()) {
            next.push_back(std::move(*it));
            continue;
        }
        auto w = std::make_unique<Watched>();
        w->robot = r;
        w->link = new RobotLink(this);
        w->link->setClientName(QStringLiteral("waymark-studio-robots"));
        Watched* p = w.get();
        connect(w->link, &RobotLink::stateChanged, this, [this, p](RobotLink::State s) {
            p->linkText = s == RobotLink::State::Connected    ? tr("connected")
                          : s == RobotLink::State::Connecting ? tr("connecting")
                                                              : p->linkText;
            if (s == RobotLink::State::Connected) {
                p->link->send(TelemetrySubscribe{2.0});
                p->link->send(StatusRequest{}, [p](const Reply& r) {
                    if (r.ok)
                        p->mapId = parseStatusReply(r.fields).map_id;
                });
            }
            for (int row = 0; row < int(watched_.size()); ++row)
                if (watched_[size_t(row)].get() == p)
                    refreshRow(row);
        });
        connect(w->link, &RobotLink::disconnected, this, [this, p](const QString& why) {
            p->linkText = why;
            p->telemetry.reset();
            for (int row = 0; row < int(watched_.size()); ++row)
                if (watched_[size_t(row)].get() == p)
                    refreshRow(row);
            emitPoses();
        });
        connect(w->link, &RobotLink::telemetryReceived, this, [this, p](const TelemetryEvent& e) {
            p->telemetry = e;
            for (int row = 0; row < int(watched_.size()); ++row)
                if (watched_[size_t(row)].get() == p)
                    refreshRow(row);
            emitPoses();
        });
        connectWatched(*w);
        next.push_back(std::move(w));
    }
    for (auto& w : watched_)
        if (w)
            w->link->deleteLater(); // removed from the list: its link ends
    watched_ = std::move(next);
    table_->setRowCount(int(watched_.size()));
    for (int row = 0; row < int(watched_.size()); ++row)
        refreshRow(row);
    emitPoses();
}

void RobotsDock::refreshRow(int row) {
    const Watched& w = *watched_[size_t(row)];
    const auto set = [&](int column, const QString& text) {
        auto* item = table_->item(row, column);
        if (!item)
            table_->setItem(row, column, item = new QTableWidgetItem);
        item->setText(text);
    };
    set(Name, QString::fromStdString(w.robot.name));
    set(Address,
        QStringLiteral("%1:%2").arg(QString::fromStdString(w.robot.host)).arg(w.robot.port));
    set(Link, w.linkText.isEmpty() ? tr("connecting") : w.linkText);
    const bool up = w.link->state() == RobotLink::State::Connected && w.telemetry;
    set(State, up ? robotStateName(w.telemetry->state) : QString());
    QString where;
    if (up) {
        const bool ours = doc_->robotMap() && w.mapId && *w.mapId == doc_->robotMap()->map_id;
        if (!w.mapId)
            where = tr("no map");
        else if (!ours)
            where = tr("another map");
        else if (const auto p = doc_->robotPoseOnUserMap(
                     Pose2(w.telemetry->pose.x, w.telemetry->pose.y, w.telemetry->pose.theta)))
            where = QStringLiteral("%1, %2").arg(p->x(), 0, 'f', 2).arg(p->y(), 0, 'f', 2);
    }
    set(Position, where);
    QString mission;
    if (up && w.telemetry->mission)
        mission = QStringLiteral("%1 %2 %")
                      .arg(QString::fromStdString(w.telemetry->mission->id))
                      .arg(int(w.telemetry->mission->progress * 100.0));
    set(Mission, mission);
}

void RobotsDock::emitPoses() {
    std::vector<FleetPose> poses;
    for (const auto& w : watched_) {
        if (!w->telemetry || w->link->state() != RobotLink::State::Connected || !w->mapId ||
            !doc_->robotMap() || *w->mapId != doc_->robotMap()->map_id ||
            w->telemetry->state == RobotState::Learning)
            continue;
        const auto& p = w->telemetry->pose;
        const Pose2 estimate(p.x, p.y, p.theta);
        if (const auto onUser = doc_->robotPoseOnUserMap(estimate))
            poses.push_back({QString::fromStdString(w->robot.name), estimate, *onUser});
    }
    emit posesChanged(poses);
}

} // namespace waymark::studio
