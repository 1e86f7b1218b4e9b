// Scrolling a panel with the mouse wheel over a spin box scrolls the panel and leaves the value
// alone, unless the spin box was clicked (has the focus); the robot console's port is guarded.
#include "test_support.hpp"

#include "main_window.hpp"
#include "wheel_guard.hpp"

#include <QApplication>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTest>
#include <QVBoxLayout>
#include <QWheelEvent>

using namespace waymark;
using namespace waymark::studio;

namespace {

// Sends one notch of the wheel (away from the user: scroll up / step up) to `w`'s centre.
void wheel(QWidget* w, int notches) {
    const QPointF at = QPointF(w->rect().center());
    QWheelEvent e(at, w->mapToGlobal(at), QPoint(), QPoint(0, 120 * notches), Qt::NoButton,
                  Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &e);
}

} // namespace

class WheelGuardTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { test_support::isolateSettings(); }
    void theWheelScrollsThePanelNotTheValue();
    void theConsolePortIsGuarded();
};

void WheelGuardTest::theWheelScrollsThePanelNotTheValue() {
    QScrollArea area;
    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);
    auto* spin = new QSpinBox;
    spin->setRange(1, 65535);
    spin->setValue(7600);
    layout->addWidget(spin);
    layout->addSpacing(2000); // taller than the area: it scrolls
    area.setWidget(panel);
    area.resize(300, 200);
    area.show();
    QVERIFY(QTest::qWaitForWindowExposed(&area));
    WheelGuard::install(spin);

    area.setFocus(); // the window's activation may have given the spin box the focus
    QVERIFY(!spin->hasFocus());
    area.verticalScrollBar()->setValue(0);
    wheel(spin, -3); // scroll down over the spin box
    QCOMPARE(spin->value(), 7600);
    QVERIFY(area.verticalScrollBar()->value() > 0);

    // Clicked, it takes the wheel as usual.
    area.verticalScrollBar()->setValue(0);
    QTest::mouseClick(spin, Qt::LeftButton, {}, QPoint(5, spin->height() / 2));
    QVERIFY(spin->hasFocus());
    wheel(spin, 1);
    QCOMPARE(spin->value(), 7601);
}

void WheelGuardTest::theConsolePortIsGuarded() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSpinBox* port = nullptr;
    for (QSpinBox* s : window.findChildren<QSpinBox*>())
        if (s->maximum() == 65535)
            port = s;
    QVERIFY(port);
    const int before = port->value();
    window.setFocus();
    QVERIFY(!port->hasFocus());
    wheel(port, 5);
    QCOMPARE(port->value(), before);
}

QTEST_MAIN(WheelGuardTest)
#include "wheel_guard_test.moc"
