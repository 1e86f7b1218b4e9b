#pragma once

#include <QObject>

namespace waymark::robotd {

// Turns SIGTERM and SIGINT into a Qt signal delivered on the event loop (the self-pipe trick:
// a signal handler may only write to a file descriptor).
class UnixSignals : public QObject {
    Q_OBJECT
  public:
    explicit UnixSignals(QObject* parent = nullptr);

  signals:
    void terminate(int signal);
};

} // namespace waymark::robotd
