#pragma once

#include <QString>
#include <QWidget>

#include <utility>
#include <vector>

namespace waymark::widgets {

// The live belief of topological localisation: one horizontal bar per candidate state
// ("n3→n5", value 0..1), largest first, the leader highlighted. Only the first kMaxBars are
// drawn; a last line counts the others.
class TopoBeliefBars : public QWidget {
    Q_OBJECT
  public:
    explicit TopoBeliefBars(QWidget* parent = nullptr);

    // Shows `beliefs` (label, value in 0..1; values outside are clamped), sorted by value.
    void setBeliefs(std::vector<std::pair<QString, double>> beliefs);
    // The beliefs as shown: sorted, largest first.
    const std::vector<std::pair<QString, double>>& beliefs() const { return beliefs_; }
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

    static constexpr int kMaxBars = 8;

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    int rowHeight() const;
    int shownRows() const;

    std::vector<std::pair<QString, double>> beliefs_;
};

} // namespace waymark::widgets
