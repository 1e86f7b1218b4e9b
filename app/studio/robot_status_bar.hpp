#pragma once

#include <QObject>

class QLabel;
class QProgressBar;
class QStatusBar;

namespace waymark::studio {

class RobotLink;

// The robot's part of the studio's status bar: the connection, the robot's state and a
// progress bar that shows the running mission's progress, or a learning tour's while one runs.
class RobotStatusBar : public QObject {
    Q_OBJECT
  public:
    // Adds the labels and the bar (object name "progressBar") to `bar` and follows `link`.
    RobotStatusBar(QStatusBar* bar, RobotLink* link, QObject* parent = nullptr);

    // A learning tour started: the bar shows its progress (setLearningProgress) until
    // endLearning, missions' progress aside.
    void beginLearning();
    void setLearningProgress(int percent);
    void endLearning();

  private:
    RobotLink* link_;
    QLabel* connection_;
    QLabel* state_;
    QProgressBar* progress_;
    bool learning_ = false;
};

} // namespace waymark::studio
