#include "topo_belief_bars.hpp"

#include "map_items.hpp"

#include <QFontMetrics>
#include <QPainter>

#include <algorithm>

namespace waymark::widgets {

TopoBeliefBars::TopoBeliefBars(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
}

void TopoBeliefBars::setBeliefs(std::vector<std::pair<QString, double>> beliefs) {
    for (auto& [label, value] : beliefs)
        value = std::clamp(value, 0.0, 1.0);
    std::stable_sort(beliefs.begin(), beliefs.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    beliefs_ = std::move(beliefs);
    updateGeometry();
    update();
}

int TopoBeliefBars::rowHeight() const {
    return fontMetrics().height() + 4;
}

int TopoBeliefBars::shownRows() const {
    const int n = int(beliefs_.size());
    // The empty state and the "+k more" line take one row each.
    return n == 0 ? 1 : std::min(n, kMaxBars) + (n > kMaxBars ? 1 : 0);
}

QSize TopoBeliefBars::sizeHint() const {
    return {240, shownRows() * rowHeight() + 4};
}

QSize TopoBeliefBars::minimumSizeHint() const {
    return {120, shownRows() * rowHeight() + 4};
}

void TopoBeliefBars::paintEvent(QPaintEvent*) {
    QPainter p(this);
    const int h = rowHeight();
    const QFontMetrics fm = fontMetrics();
    if (beliefs_.empty()) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(QRect(4, 2, width() - 8, h), Qt::AlignVCenter,
                   tr("No belief: the robot is not localising."));
        return;
    }
    int labelWidth = 0;
    for (const auto& [label, value] : beliefs_)
        labelWidth = std::max(labelWidth, fm.horizontalAdvance(label));
    labelWidth += 8;
    const int valueWidth = fm.horizontalAdvance(QStringLiteral("100 %")) + 8;
    const int barWidth = std::max(10, width() - labelWidth - valueWidth - 8);
    const int n = std::min(int(beliefs_.size()), kMaxBars);
    for (int i = 0; i < n; ++i) {
        const auto& [label, value] = beliefs_[size_t(i)];
        const int y = 2 + i * h;
        const bool leader = i == 0 && value > 0;
        QFont f = font();
        f.setBold(leader);
        p.setFont(f);
        p.setPen(palette().color(QPalette::WindowText));
        p.drawText(QRect(4, y, labelWidth - 4, h), Qt::AlignVCenter, label);
        const QRect track(4 + labelWidth, y + 3, barWidth, h - 6);
        p.fillRect(track, QColor(225, 228, 232));
        const QColor fill = leader ? palette::kRobot : QColor(120, 144, 170);
        p.fillRect(QRect(track.topLeft(), QSize(int(value * barWidth + 0.5), track.height())),
                   fill);
        p.drawText(QRect(track.right() + 6, y, valueWidth, h), Qt::AlignVCenter,
                   QStringLiteral("%1 %").arg(value * 100, 0, 'f', 0));
    }
    if (int(beliefs_.size()) > kMaxBars) {
        p.setFont(font());
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(QRect(4, 2 + n * h, width() - 8, h), Qt::AlignVCenter,
                   tr("and %1 more states").arg(int(beliefs_.size()) - kMaxBars));
    }
}

} // namespace waymark::widgets
