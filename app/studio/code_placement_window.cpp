#include "code_placement_window.hpp"

#include "base/json_file.hpp"
#include "coverage_scene.hpp"
#include "map_view.hpp"
#include "print_codes_dialog.hpp"
#include "sim/code_placement_world.hpp"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoCommand>
#include <QUndoStack>

#include <set>

namespace waymark::studio {

namespace {

// One edit of the layout, as the layouts before and after it. Successive code size changes
// (a spin box stepping) merge into one step.
class SetLayoutCommand : public QUndoCommand {
  public:
    SetLayoutCommand(CodePlacementWindow* w, CodeLayout before, CodeLayout after,
                     const QString& text, int mergeId = -1)
        : QUndoCommand(text), window_(w), before_(std::move(before)), after_(std::move(after)),
          mergeId_(mergeId) {}
    void redo() override { window_->applyLayout(after_); }
    void undo() override { window_->applyLayout(before_); }
    int id() const override { return mergeId_; }
    bool mergeWith(const QUndoCommand* other) override {
        after_ = static_cast<const SetLayoutCommand*>(other)->after_;
        return true;
    }

  private:
    CodePlacementWindow* window_;
    CodeLayout before_, after_;
    int mergeId_;
};

constexpr int kSizeMergeId = 1;

} // namespace

CodePlacementWindow::CodePlacementWindow(QWidget* parent)
    : QMainWindow(parent), scene_(new widgets::CoverageScene(this)),
      view_(new widgets::MapView(this)), undo_(new QUndoStack(this)) {
    setObjectName(QStringLiteral("codePlacementWindow"));
    setWindowTitle(tr("Code placement"));
    view_->setScene(scene_);
    view_->setObjectName(QStringLiteral("coverageView"));
    setCentralWidget(view_);

    QToolBar* bar = addToolBar(tr("Placement"));
    bar->setObjectName(QStringLiteral("placementToolBar"));
    bar->setMovable(false);
    QAction* open = bar->addAction(tr("Open world…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open world"), QString(), tr("Waymark worlds (*.world.json *.json)"));
        if (!path.isEmpty())
            openWorld(path);
    });
    open->setShortcut(QKeySequence::Open);
    QAction* save = bar->addAction(tr("Save world…"), this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Save world with these codes"), path_, tr("Waymark worlds (*.world.json)"));
        if (!path.isEmpty())
            saveWorld(path);
    });
    save->setShortcut(QKeySequence::Save);
    bar->addAction(tr("Print codes…"), this, [this] {
        PrintCodesDialog dialog(this);
        QStringList labels;
        for (const auto& l : layout_.labels)
            labels << l;
        dialog.labelsEdit()->setText(labels.join(QLatin1Char(',')));
        dialog.sideSpin()->setValue(layout_.size_m * 100.0);
        dialog.exec();
    });
    bar->addSeparator();
    bar->addWidget(new QLabel(tr("Side (m)"), this));
    size_ = new QDoubleSpinBox(this);
    size_->setObjectName(QStringLiteral("codeSizeSpin"));
    size_->setRange(0.02, 0.5);
    size_->setDecimals(3);
    size_->setSingleStep(0.01);
    size_->setValue(0.08);
    size_->setToolTip(tr("Printed side of the codes: the readable range grows with it (2.5 m "
                         "for 8 cm)"));
    bar->addWidget(size_);
    bar->addWidget(new QLabel(tr("Codes per place"), this));
    k_ = new QSpinBox(this);
    k_->setObjectName(QStringLiteral("kSpin"));
    k_->setRange(1, 4);
    k_->setToolTip(tr("How many codes every reachable place should read (2 lets neighbouring "
                      "observation points share codes)"));
    bar->addWidget(k_);
    bar->addWidget(new QLabel(tr("At most"), this));
    maxCodes_ = new QSpinBox(this);
    maxCodes_->setObjectName(QStringLiteral("maxCodesSpin"));
    maxCodes_->setRange(0, 999);
    maxCodes_->setSpecialValueText(tr("any number"));
    maxCodes_->setSuffix(tr(" codes"));
    bar->addWidget(maxCodes_);
    planAction_ = bar->addAction(tr("Plan"), this, &CodePlacementWindow::plan);
    planAction_->setObjectName(QStringLiteral("planCodesAction"));
    planAction_->setToolTip(tr("Propose codes on the walls so that every reachable place reads "
                               "enough of them (replaces the layout; undoable)"));
    planAction_->setEnabled(false);
    bar->addSeparator();
    QAction* undo = undo_->createUndoAction(this, tr("Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = undo_->createRedoAction(this, tr("Redo"));
    redo->setShortcut(QKeySequence::Redo);
    bar->addAction(undo);
    bar->addAction(redo);

    coverage_ = new QLabel(this);
    coverage_->setObjectName(QStringLiteral("coverageLabel"));
    statusBar()->addWidget(coverage_, 1);
    statusBar()->addPermanentWidget(
        new QLabel(tr("<span style='color:#e53935'>■</span> no code "
                      "<span style='color:#fb8c00'>■</span> too few "
                      "<span style='color:#43a047'>■</span> enough — drag codes along the "
                      "walls, double-click a wall to add one, Delete removes"),
                   this));

    connect(size_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (std::abs(v - layout_.size_m) < 1e-12)
            return;
        CodeLayout after = layout_;
        after.size_m = v;
        pushLayout(after, tr("Code side %1 cm").arg(v * 100.0, 0, 'f', 1));
    });
    connect(k_, &QSpinBox::valueChanged, this, [this] { refreshCoverage(); });
    connect(scene_, &widgets::CoverageScene::codeMoveRequested, this,
            &CodePlacementWindow::moveCode);
    connect(scene_, &widgets::CoverageScene::codeAddRequested, this, &CodePlacementWindow::addCode);
    connect(scene_, &widgets::CoverageScene::codesRemoveRequested, this,
            &CodePlacementWindow::removeCodes);
    connect(scene_, &widgets::CoverageScene::coverageChanged, this, [this](double c) {
        if (!hasWorld_) {
            coverage_->setText(tr("Open a world file to see where its codes are read."));
            return;
        }
        coverage_->setText(tr("Coverage %1 % of %2 places read %3 code(s) or more — %4 codes")
                               .arg(100.0 * c, 0, 'f', 1)
                               .arg(scene_->places().size())
                               .arg(scene_->k())
                               .arg(layout_.codes.size()));
    });
    resize(1100, 520);
    refreshCoverage();
}

CodePlacementWindow::~CodePlacementWindow() = default;

bool CodePlacementWindow::openWorld(const QString& path) {
    World world;
    PlacementSite site;
    try {
        world = loadWorld(path.toStdString());
        site = placementSiteFor(world);
    } catch (const std::exception& e) {
        fail(tr("Cannot open %1: %2").arg(path, QString::fromStdString(e.what())));
        return false;
    }
    world_ = world;
    hasWorld_ = true;
    path_ = path;
    lastError_.clear();
    CodeLayout layout;
    layout.codes = placedCodesOf(world_);
    for (const auto& c : world_.codes)
        layout.labels.push_back(QString::fromStdString(c.label));
    if (!world_.codes.empty())
        layout.size_m = world_.codes.front().size;
    undo_->clear();
    scene_->setSite(site.walls, site.places, 0.25);
    applyLayout(layout);
    planAction_->setEnabled(true);
    setWindowTitle(tr("Code placement — %1").arg(QFileInfo(path).fileName()));
    view_->fitToContent();
    return true;
}

bool CodePlacementWindow::saveWorld(const QString& path) {
    if (!hasWorld_) {
        fail(tr("Open a world first."));
        return false;
    }
    std::vector<std::string> labels;
    for (const auto& l : layout_.labels)
        labels.push_back(l.toStdString());
    const World out = worldWithPlacedCodes(world_, layout_.codes, labels, layout_.size_m);
    try {
        writeJsonFileAtomic(path.toStdString(), worldToOrderedJson(out));
    } catch (const std::exception& e) {
        fail(tr("Cannot save %1: %2").arg(path, QString::fromStdString(e.what())));
        return false;
    }
    undo_->setClean();
    statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
    return true;
}

void CodePlacementWindow::plan() {
    if (!hasWorld_)
        return;
    CodePlacementParams params;
    params.visibility = visibility();
    params.k = k_->value();
    if (maxCodes_->value() > 0)
        params.max_codes = maxCodes_->value();
    const CodePlacement p = planCodePlacement(scene_->walls(), scene_->places(), params);
    CodeLayout after;
    after.size_m = layout_.size_m;
    after.codes = p.codes;
    for (size_t i = 0; i < p.codes.size(); ++i)
        after.labels.push_back(QString::fromStdString(placementLabel(int(i))));
    pushLayout(after, tr("Plan %n code(s)", nullptr, int(p.codes.size())));
}

void CodePlacementWindow::applyLayout(const CodeLayout& layout) {
    layout_ = layout;
    {
        const QSignalBlocker block(size_);
        size_->setValue(layout_.size_m);
    }
    scene_->setCodes(layout_.codes, layout_.labels, visibility(), k_->value());
}

void CodePlacementWindow::pushLayout(CodeLayout after, const QString& text) {
    const bool sizeOnly = after.codes.size() == layout_.codes.size() &&
                          after.labels == layout_.labels && after.size_m != layout_.size_m;
    undo_->push(
        new SetLayoutCommand(this, layout_, std::move(after), text, sizeOnly ? kSizeMergeId : -1));
}

void CodePlacementWindow::moveCode(int index, const PlacedCode& to) {
    if (index < 0 || size_t(index) >= layout_.codes.size())
        return;
    CodeLayout after = layout_;
    after.codes[size_t(index)] = to;
    pushLayout(after, tr("Move code %1").arg(layout_.labels[size_t(index)]));
}

void CodePlacementWindow::addCode(const PlacedCode& code) {
    CodeLayout after = layout_;
    const QString label = nextLabel();
    after.codes.push_back(code);
    after.labels.push_back(label);
    pushLayout(after, tr("Add code %1").arg(label));
}

void CodePlacementWindow::removeCodes(std::vector<int> indices) {
    std::sort(indices.rbegin(), indices.rend());
    CodeLayout after = layout_;
    QStringList names;
    for (int i : indices) {
        if (i < 0 || size_t(i) >= after.codes.size())
            continue;
        names.prepend(after.labels[size_t(i)]);
        after.codes.erase(after.codes.begin() + i);
        after.labels.erase(after.labels.begin() + i);
    }
    if (names.isEmpty())
        return;
    pushLayout(after, tr("Remove %1").arg(names.join(QStringLiteral(", "))));
}

void CodePlacementWindow::refreshCoverage() {
    scene_->setCodes(layout_.codes, layout_.labels, visibility(), k_->value());
}

void CodePlacementWindow::fail(const QString& message) {
    lastError_ = message;
    statusBar()->showMessage(message); // stays until the next message, as the studio's errors
}

CodeVisibility CodePlacementWindow::visibility() const {
    return visibilityForCodeSize(layout_.size_m);
}

QString CodePlacementWindow::nextLabel() const {
    const std::set<QString> taken(layout_.labels.begin(), layout_.labels.end());
    for (int n = 0;; ++n) {
        const QString l = QString::fromStdString(placementLabel(n));
        if (!taken.count(l))
            return l;
    }
}

} // namespace waymark::studio
