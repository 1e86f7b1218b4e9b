#pragma once

#include "marker_map_scene.hpp"
#include "markers/code_placement.hpp"

#include <QGraphicsScene>
#include <QString>

#include <vector>

class QGraphicsPixmapItem;

namespace waymark::widgets {

class CoverageScene;

// A code of a placement: the marker map's code arrow, draggable along the walls (it snaps to
// the nearest wall and turns its face away from it while dragged) and selectable.
class PlacementCodeItem : public CodeArrowItem {
  public:
    PlacementCodeItem(int index, const PlacedCode& code, const QString& label,
                      CoverageScene* scene);
    int index() const { return index_; }
    // Where the item stands now (during a drag: the snapped place under the pointer).
    const PlacedCode& code() const { return code_; }
    // The bar and the arrow only: the bounding box leaves room for the label, far too wide to
    // pick codes by.
    QPainterPath shape() const override;

  protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;

  private:
    int index_;
    PlacedCode code_, pressed_;
    CoverageScene* owner_;
};

// The coverage of a code layout over a building outline (paper Appendix A, Fig. 7): the walls,
// a heat map of how many codes each reachable place reads (red none, orange fewer than k,
// greens k and more) and the codes. Dragging a code previews the coverage live and, on
// release, asks for the move (codeMoveRequested); a double click near a wall asks for a code
// there, Delete for the removal of the selected codes. The owner turns requests into undoable
// edits and calls setCodes.
class CoverageScene : public QGraphicsScene {
    Q_OBJECT
  public:
    explicit CoverageScene(QObject* parent = nullptr);

    // Shows a building: its walls and the reachable places (centres of a `step` grid).
    void setSite(const std::vector<PlacementWall>& walls,
                 const std::vector<Eigen::Vector2d>& places, double step);
    // Shows `codes` (labels in the same order) and their coverage at `vis`, `k`.
    void setCodes(const std::vector<PlacedCode>& codes, const std::vector<QString>& labels,
                  const CodeVisibility& vis, int k);

    const std::vector<PlacementWall>& walls() const { return walls_; }
    const std::vector<Eigen::Vector2d>& places() const { return places_; }
    const std::vector<int>& counts() const { return counts_; }
    // Places reading at least k codes, over all places (1 without places).
    double coverage() const;
    int k() const { return k_; }
    const std::vector<PlacementCodeItem*>& codeItems() const { return items_; }
    QGraphicsPixmapItem* heatItem() const { return heat_; }

    // Returns the wall spot nearest `p` (scene = building coordinates), facing `p`.
    std::optional<PlacedCode> snap(const QPointF& p) const;
    // A code item is being dragged to `code`: recolours the heat map for that layout.
    void previewMove(int index, const PlacedCode& code);
    // A drag of code `index` ended at `code` (queued: the owner may rebuild the items).
    void finishMove(int index, const PlacedCode& to);

  signals:
    void codeMoveRequested(int index, waymark::PlacedCode to);
    void codeAddRequested(waymark::PlacedCode code);
    void codesRemoveRequested(std::vector<int> indices);
    // The coverage shown changed (a new layout, or a drag preview).
    void coverageChanged(double coverage);

  protected:
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

  private:
    void paintHeat();

    std::vector<PlacementWall> walls_;
    std::vector<Eigen::Vector2d> places_;
    double step_ = 0.25;
    Eigen::Vector2d origin_ = Eigen::Vector2d::Zero(); // lower corner of the places' grid
    int columns_ = 0, rows_ = 0;
    std::vector<PlacedCode> codes_;
    std::vector<int> counts_;
    CodeVisibility vis_;
    int k_ = 1;
    std::vector<QGraphicsItem*> wallItems_;
    std::vector<PlacementCodeItem*> items_;
    QGraphicsPixmapItem* heat_ = nullptr;
};

// The heat map's colour for a place reading `count` codes when `k` are wanted.
QColor coverageColor(int count, int k);

} // namespace waymark::widgets
