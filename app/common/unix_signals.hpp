#pragma once

#include <QObject>

namespace waymark::app {

// Turns SIGTERM, SIGINT and SIGHUP into a Qt signal delivered on the event loop (the self-pipe
// trick: a signal handler may only write to a file descriptor). One instance per process.
class UnixSignals : public QObject {
    Q_OBJECT
  public:
    explicit UnixSignals(QObject* parent = nullptr);

  signals:
    void terminate(int signal);
};

} // namespace waymark::app
