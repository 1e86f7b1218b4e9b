#pragma once

#include <QString>

class QWidget;

namespace waymark::studio {

// Returns the About box's text: the studio's version and those of Qt, OpenCV, libdmtx and
// QCustomPlot it runs on (rich text).
QString aboutText();

// Returns the keyboard shortcuts of every action in `window`'s menus and tool bars, one
// "shortcut — action" row each, sorted by action (rich text, a table).
QString shortcutsText(const QWidget* window);

} // namespace waymark::studio
