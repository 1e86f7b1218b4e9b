#pragma once

#include "geometry/pose2.hpp"
#include "project_file.hpp"

#include <QString>
#include <QTimer>
#include <QWidget>

#include <map>
#include <memory>
#include <optional>
#include <vector>

class QLineEdit;
class QPushButton;
class QTableWidget;

namespace waymark::studio {

class ProjectDocument;
class RobotLink;

// A watched robot's place, for the map views: its estimate in the robot map it shares with the
// project, and where that falls on the user map.
struct FleetPose {
    QString name;
    Pose2 robot_map; // the robot's own estimate (telemetry)
    Pose2 user_map;
};

// The Robots dock: the project's robots (an undoable list, saved with the project), each
// watched over its own observer link: connection, state, position on the user map when it holds
// this project's map, mission and progress. "Drive" hands a robot to the console (its one
// controller link), so routes, uploads and missions go to the robot selected here.
class RobotsDock : public QWidget {
    Q_OBJECT
  public:
    RobotsDock(ProjectDocument* doc, QWidget* parent = nullptr);
    ~RobotsDock() override;

    QTableWidget* table() const { return table_; }
    // The observer link of robot `row` (for tests), nullptr when out of range.
    RobotLink* linkOf(int row) const;

    enum Column { Name, Address, Link, State, Position, Mission, ColumnCount };

  signals:
    // The operator picked the robot to drive: the console connects to it as the controller
    // (with `token` when one was given here, else the console's own).
    void driveRequested(const QString& host, quint16 port, bool tls, const QString& token);
    // Where the watched robots stand (those that hold the project's map).
    void posesChanged(const std::vector<waymark::studio::FleetPose>& poses);

  private:
    struct Watched;
    void syncWithDocument();
    void connectWatched(Watched& w);
    void refreshRow(int row);
    void addFromForm();
    void emitPoses();

    ProjectDocument* doc_;
    QLineEdit* name_;
    QLineEdit* address_;
    QLineEdit* token_; // a robot's token, kept for this session only (never saved)
    std::map<std::string, QString> tokens_; // robot name -> token given this session
    QPushButton *add_, *remove_, *drive_;
    QTableWidget* table_;
    std::vector<std::unique_ptr<Watched>> watched_;
    QTimer retry_; // reconnects the robots that are not connected
    QTimer poll_;  // asks each robot its status (its map may change)
};

} // namespace waymark::studio
