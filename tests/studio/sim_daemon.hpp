// Starting a simulated waymarkd for a studio test: one helper instead of a copy per test.
#pragma once

#include "child_process.hpp"

#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTest>

namespace waymark::test_support {

// Starts $WAYMARKD --sim `scenario` on a free loopback port in `daemon`, which ends with the
// test process even when that is killed, writing its port to `portFile`; `extra` arguments
// follow. Returns the port it listens on, or 0 when WAYMARKD is unset or it did not start.
inline quint16 startSimDaemon(QProcess& daemon, const QString& scenario, const QString& portFile,
                              const QStringList& extra = {}) {
    const QString exe = qEnvironmentVariable("WAYMARKD");
    if (exe.isEmpty())
        return 0;
    daemon.setProcessChannelMode(QProcess::ForwardedChannels);
    app::endWithParent(daemon);
    daemon.start(exe, QStringList{QStringLiteral("--sim"), scenario, QStringLiteral("--listen"),
                                  QStringLiteral("127.0.0.1:0"), QStringLiteral("--port-file"),
                                  portFile} +
                          extra);
    if (!daemon.waitForStarted(10000))
        return 0;
    QFile f(portFile);
    // The port file appears once the daemon listens; a daemon that exits never writes it.
    for (int i = 0; i < 600 && f.size() <= 0 && daemon.state() == QProcess::Running; ++i)
        QTest::qWait(50);
    if (f.size() <= 0 || !f.open(QIODevice::ReadOnly))
        return 0;
    return static_cast<quint16>(f.readAll().trimmed().toUInt());
}

// Stops a daemon startSimDaemon started, if it still runs.
inline void stopSimDaemon(QProcess& daemon) {
    if (daemon.state() == QProcess::NotRunning)
        return;
    daemon.terminate();
    if (!daemon.waitForFinished(10000)) {
        daemon.kill();
        daemon.waitForFinished(5000);
    }
}

} // namespace waymark::test_support
