// The studio over TLS against a real `waymarkd --tls-cert --tls-key`: the console's TLS box,
// the trust prompt for an unknown robot (clicked), the known-robots list it writes, a changed
// certificate refused before hello, a plain link to a TLS robot told why. Waits are for socket
// events and for the prompt to appear, with generous limits.
#include "project_document.hpp"
#include "robot_console.hpp"
#include "robot_link.hpp"

#include "sim_daemon.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

using namespace waymark;
using namespace waymark::protocol;
using namespace waymark::studio;

namespace {
// `openssl x509 -noout -fingerprint -sha256 -in tests/data/tls/robot.crt`
const QString kRobotSha256 = QStringLiteral(
    "38:BA:6F:3C:6A:C9:F9:E5:14:84:EF:15:9A:E3:19:1B:F7:6A:2F:A6:98:63:EB:E8:6A:79:5C:6D:12:9A:"
    "C6:D8");

QPushButton* button(QWidget& parent, const QString& text) {
    for (auto* b : parent.findChildren<QPushButton*>())
        if (b->text() == text)
            return b;
    return nullptr;
}
} // namespace

class TlsLinkTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void cleanupTestCase();
    void theConsoleAsksOnceThenRemembersTheRobot();
    void aChangedCertificateIsRefusedBeforeHello();
    void aPlainLinkToATlsRobotIsToldWhy();
    void aSlowAnswerOutlivingTheHelloTimeoutStillConnects();
    void aTlsLinkToAPlainRobotIsToldWhyOnce();

  private:
    // Starts a TLS waymarkd in `daemon` with `extra` arguments; returns its port (0: failed).
    quint16 startDaemon(QProcess& daemon, const QString& name, const QStringList& extra = {},
                        bool tls = true);
    QProcess daemon_;
    QTemporaryDir dir_;
    quint16 port_ = 0;
    QString known_;
};

quint16 TlsLinkTest::startDaemon(QProcess& daemon, const QString& name, const QStringList& extra,
                                 bool tls) {
    const QString dir = QStringLiteral(WAYMARK_SOURCE_DIR "/tests/data/tls/");
    QStringList args;
    if (tls)
        args << QStringLiteral("--tls-cert") << dir + "robot.crt" << QStringLiteral("--tls-key")
             << dir + "robot.key";
    return test_support::startSimDaemon(
        daemon, QStringLiteral(WAYMARK_SOURCE_DIR "/tests/cli/data/tiny.scenario.json"),
        dir_.filePath(name + ".port"), args + extra);
}

void TlsLinkTest::initTestCase() {
    QVERIFY2(!qEnvironmentVariable("WAYMARKD").isEmpty(), "WAYMARKD not set");
    known_ = dir_.filePath(QStringLiteral("config/known_robots"));
    port_ = startDaemon(daemon_, QStringLiteral("main"));
    QVERIFY(port_ > 0);
}

void TlsLinkTest::cleanupTestCase() {
    test_support::stopSimDaemon(daemon_);
}

void TlsLinkTest::theConsoleAsksOnceThenRemembersTheRobot() {
    RobotLink link;
    link.setKnownRobotsFile(known_);
    ProjectDocument doc;
    RobotConsole console(&link, &doc);
    console.setEndpoint(QStringLiteral("127.0.0.1"), port_);
    console.show();
    auto* tls = console.findChild<QCheckBox*>(QStringLiteral("tlsCheck"));
    QVERIFY(tls);
    QTest::mouseClick(tls, Qt::LeftButton);
    QVERIFY(tls->isChecked());

    // The prompt is modal: a timer polls for it and answers by clicking, as a person would.
    QString shownText;
    int prompts = 0;
    QTimer answer;
    connect(&answer, &QTimer::timeout, this, [&] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box || box->objectName() != QLatin1String("trustRobotBox"))
            return;
        ++prompts;
        shownText = box->text() + "\n" + box->informativeText();
        QTest::mouseClick(box->button(QMessageBox::Yes), Qt::LeftButton);
    });
    answer.start(20);

    QSignalSpy connected(&link, &RobotLink::connected);
    QTest::mouseClick(button(console, QStringLiteral("Connect")), Qt::LeftButton);
    QVERIFY(connected.wait(30000));
    QCOMPARE(prompts, 1);
    // The fingerprint in two lines of 16 pairs, so it never wraps inside a pair.
    QVERIFY2(shownText.contains(kRobotSha256.left(47) + "\n" + kRobotSha256.mid(48)),
             qPrintable(shownText));
    QVERIFY(shownText.contains(QStringLiteral("127.0.0.1:%1").arg(port_)));
    QCOMPARE(link.peerFingerprint(), kRobotSha256);
    QFile list(known_);
    QVERIFY(list.open(QIODevice::ReadOnly));
    QVERIFY(QString::fromUtf8(list.readAll())
                .contains(QStringLiteral("127.0.0.1:%1 ").arg(port_) + kRobotSha256));

    // Requests work over TLS.
    std::optional<Reply> status;
    link.send(StatusRequest{}, [&](const Reply& r) { status = r; });
    QTRY_VERIFY_WITH_TIMEOUT(status.has_value(), 20000);
    QVERIFY(status->ok);

    // Known now: the second connection asks nothing.
    QSignalSpy gone(&link, &RobotLink::disconnected);
    QTest::mouseClick(button(console, QStringLiteral("Disconnect")), Qt::LeftButton);
    QVERIFY(gone.wait(20000));
    QTest::mouseClick(button(console, QStringLiteral("Connect")), Qt::LeftButton);
    QVERIFY(connected.wait(30000));
    QCOMPARE(prompts, 1);
    link.disconnectFromRobot();
}

void TlsLinkTest::aChangedCertificateIsRefusedBeforeHello() {
    const QString list = dir_.filePath(QStringLiteral("changed_robots"));
    QFile f(list);
    QVERIFY(f.open(QIODevice::WriteOnly));
    const QString other = "00" + kRobotSha256.mid(2);
    f.write(QStringLiteral("127.0.0.1:%1 %2\n").arg(port_).arg(other).toUtf8());
    f.close();
    RobotLink link;
    link.setKnownRobotsFile(list);
    bool asked = false;
    link.setTrustPrompt([&](const QString&, const QString&) { return asked = true; });
    QSignalSpy connected(&link, &RobotLink::connected);
    QSignalSpy gone(&link, &RobotLink::disconnected);
    link.connectToRobot(QStringLiteral("127.0.0.1"), port_, {}, Role::Controller, /*tls=*/true);
    QVERIFY(gone.wait(30000));
    const QString why = gone.first().first().toString();
    QVERIFY2(why.contains(QStringLiteral("CHANGED")) && why.contains(other) &&
                 why.contains(kRobotSha256),
             qPrintable(why));
    QVERIFY(!asked);               // a changed certificate is never offered for trust
    QCOMPARE(connected.size(), 0); // and hello (with its token) was never sent
    QCOMPARE(link.state(), RobotLink::State::Disconnected);
}

void TlsLinkTest::aPlainLinkToATlsRobotIsToldWhy() {
    RobotLink link;
    QSignalSpy gone(&link, &RobotLink::disconnected);
    link.connectToRobot(QStringLiteral("127.0.0.1"), port_);
    QVERIFY(gone.wait(30000));
    const QString why = gone.first().first().toString();
    QVERIFY2(why.contains(QStringLiteral("TLS connections only")), qPrintable(why));
}

void TlsLinkTest::aSlowAnswerOutlivingTheHelloTimeoutStillConnects() {
    // A robot that closes a connection without hello after 0.5 s, and a person who answers
    // only after it did: the link remembers the robot and connects again, without asking.
    QProcess strict;
    const quint16 port = startDaemon(strict, QStringLiteral("strict"),
                                     {QStringLiteral("--hello-timeout"), QStringLiteral("0.5")});
    QVERIFY(port > 0);
    RobotLink link;
    link.setKnownRobotsFile(dir_.filePath(QStringLiteral("slow_robots")));
    int prompts = 0;
    bool closedWhileAsking = false;
    link.setTrustPrompt([&](const QString&, const QString&) {
        ++prompts;
        QSignalSpy gone(&link, &RobotLink::disconnected);
        closedWhileAsking = gone.wait(20000); // the robot's hello timeout closes it
        return true;
    });
    QSignalSpy connected(&link, &RobotLink::connected);
    link.connectToRobot(QStringLiteral("127.0.0.1"), port, {}, Role::Controller, true);
    QVERIFY(connected.wait(30000));
    QVERIFY(closedWhileAsking);
    QCOMPARE(prompts, 1);
    QCOMPARE(link.peerFingerprint(), kRobotSha256);
    link.disconnectFromRobot();
    strict.terminate();
    strict.waitForFinished(10000);
}

void TlsLinkTest::aTlsLinkToAPlainRobotIsToldWhyOnce() {
    QProcess plain;
    const quint16 port = startDaemon(plain, QStringLiteral("plain"), {}, /*tls=*/false);
    QVERIFY(port > 0);
    RobotLink link;
    link.setKnownRobotsFile(dir_.filePath(QStringLiteral("plain_robots")));
    QSignalSpy gone(&link, &RobotLink::disconnected);
    link.connectToRobot(QStringLiteral("127.0.0.1"), port, {}, Role::Controller, true);
    QVERIFY(gone.wait(30000));
    QVERIFY2(gone.first().first().toString().contains(QStringLiteral("TLS handshake failed")),
             qPrintable(gone.first().first().toString()));
    // A second report would have come from the same handler, before wait() returned.
    QCOMPARE(gone.size(), 1);
    QCOMPARE(link.state(), RobotLink::State::Disconnected);
    plain.terminate();
    plain.waitForFinished(10000);
}

QTEST_MAIN(TlsLinkTest)
#include "tls_link_test.moc"
