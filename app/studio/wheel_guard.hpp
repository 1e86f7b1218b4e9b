#pragma once

#include <QObject>

class QWidget;

namespace waymark::studio {

// Keeps a value widget (spin box, combo box) inside a scrolled panel from taking the mouse
// wheel unless it has the keyboard focus: scrolling the panel over it must not change a port or
// a modality. The wheel then goes to the panel.
class WheelGuard : public QObject {
    Q_OBJECT
  public:
    // Guards `widget` (parented to it); gives it click-to-focus so that a click still enables
    // the wheel.
    static void install(QWidget* widget);

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    using QObject::QObject;
};

} // namespace waymark::studio
