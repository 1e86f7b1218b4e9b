#pragma once

#include "markers/code_placement.hpp"
#include "sim/world.hpp"

#include <QMainWindow>
#include <QString>

#include <vector>

class QAction;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QUndoStack;

namespace waymark::widgets {
class CoverageScene;
class MapView;
} // namespace waymark::widgets

namespace waymark::studio {

// A layout of codes in the placement window: where each code is and its label.
struct CodeLayout {
    std::vector<PlacedCode> codes;
    std::vector<QString> labels;
    double size_m = 0.08; // printed side of every code
};

// File → Plan code placement: a world's building outline with the coverage of its codes as a
// heat map (paper Appendix A). Plan proposes a layout (the planner of `waymark-cli markers
// plan`); codes are dragged along the walls, added by a double click near a wall and removed
// with Delete, each an undoable edit with the coverage redrawn; Save world writes the world
// with the layout, Print codes the sheet of its labels.
class CodePlacementWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit CodePlacementWindow(QWidget* parent = nullptr);
    ~CodePlacementWindow() override;

    // Loads a waymark-world file and shows the coverage of its own codes (a new history);
    // on failure shows why and keeps what was shown. Returns whether it loaded.
    bool openWorld(const QString& path);
    // Writes the world with the current layout (whole or not at all); returns whether it did.
    bool saveWorld(const QString& path);
    // Plans a layout for the current size, k and code limit (one undoable edit).
    void plan();
    // Installs `layout` (the undo commands' entry point; no history of its own).
    void applyLayout(const CodeLayout& layout);

    const CodeLayout& layout() const { return layout_; }
    widgets::CoverageScene* scene() const { return scene_; }
    widgets::MapView* view() const { return view_; }
    QUndoStack* undoStack() const { return undo_; }
    QDoubleSpinBox* sizeSpin() const { return size_; }
    QSpinBox* kSpin() const { return k_; }
    QSpinBox* maxCodesSpin() const { return maxCodes_; }
    QAction* planAction() const { return planAction_; }
    // "Coverage 87.4 % of 595 places read 1 code or more — 16 codes".
    QLabel* coverageLabel() const { return coverage_; }
    // The last error shown in the status bar, empty when none since the last world opened.
    QString lastError() const { return lastError_; }

  private:
    void pushLayout(CodeLayout after, const QString& text);
    void moveCode(int index, const PlacedCode& to);
    void addCode(const PlacedCode& code);
    void removeCodes(std::vector<int> indices);
    void refreshCoverage();
    void fail(const QString& message);
    CodeVisibility visibility() const;
    QString nextLabel() const;

    World world_;
    bool hasWorld_ = false;
    QString path_;
    CodeLayout layout_;
    widgets::CoverageScene* scene_;
    widgets::MapView* view_;
    QUndoStack* undo_;
    QDoubleSpinBox* size_;
    QSpinBox* k_;
    QSpinBox* maxCodes_;
    QAction* planAction_;
    QLabel* coverage_;
    QString lastError_;
};

} // namespace waymark::studio
