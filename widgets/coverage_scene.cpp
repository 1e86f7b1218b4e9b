#include "coverage_scene.hpp"

#include <QCursor>
#include <QGraphicsLineItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsSceneMouseEvent>
#include <QImage>
#include <QKeyEvent>
#include <QPainterPath>
#include <QPen>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace waymark::widgets {

namespace {

MappedCode asMapped(const PlacedCode& c, const QString& label) {
    MappedCode m;
    m.label = label.toStdString();
    m.pose = Pose2(c.position, c.yaw);
    return m;
}

const QColor kCodeColor{30, 70, 160};

} // namespace

QColor coverageColor(int count, int k) {
    if (count <= 0)
        return {229, 57, 53, 150};
    if (count < k)
        return {251, 140, 0, 150};
    // k, k+1, k+2 and more: ever darker greens (more codes, more chances to read one).
    static const QColor greens[] = {{129, 199, 132, 150}, {67, 160, 71, 160}, {27, 94, 32, 170}};
    return greens[std::min(count - k, 2)];
}

// --- PlacementCodeItem

PlacementCodeItem::PlacementCodeItem(int index, const PlacedCode& code, const QString& label,
                                     CoverageScene* scene)
    : CodeArrowItem(asMapped(code, label), kCodeColor), index_(index), code_(code), pressed_(code),
      owner_(scene) {
    setFlags(ItemIsMovable | ItemIsSelectable | ItemSendsGeometryChanges);
    setCursor(Qt::OpenHandCursor);
    setZValue(20);
}

QPainterPath PlacementCodeItem::shape() const {
    QPainterPath path;
    path.addRect(QRectF(-0.12, -kBar / 2 - 0.05, kArrow + 0.17, kBar + 0.1));
    return path;
}

QVariant PlacementCodeItem::itemChange(GraphicsItemChange change, const QVariant& value) {
    if (change == ItemPositionChange && owner_) {
        // Only ever on a wall: snap the pointer's place and face away from the wall.
        if (const auto s = owner_->snap(value.toPointF())) {
            code_ = *s;
            setRotation(s->yaw * 180.0 / M_PI);
            owner_->previewMove(index_, code_);
            return QPointF(s->position.x(), s->position.y());
        }
    }
    if (change == ItemSelectedHasChanged)
        update();
    return CodeArrowItem::itemChange(change, value);
}

void PlacementCodeItem::mousePressEvent(QGraphicsSceneMouseEvent* event) {
    pressed_ = code_;
    CodeArrowItem::mousePressEvent(event);
}

void PlacementCodeItem::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
    CodeArrowItem::mouseReleaseEvent(event);
    if (owner_ && ((code_.position - pressed_.position).norm() > 1e-9 ||
                   std::abs(code_.yaw - pressed_.yaw) > 1e-9))
        owner_->finishMove(index_, code_);
}

// --- CoverageScene

CoverageScene::CoverageScene(QObject* parent) : QGraphicsScene(parent) {
    heat_ = addPixmap(QPixmap());
    heat_->setTransformationMode(Qt::FastTransformation); // crisp cells
    heat_->setZValue(0);
}

void CoverageScene::setSite(const std::vector<PlacementWall>& walls,
                            const std::vector<Eigen::Vector2d>& places, double step) {
    for (auto* w : wallItems_)
        delete w;
    wallItems_.clear();
    walls_ = walls;
    places_ = places;
    step_ = step;
    QPen pen(QColor(60, 60, 60), 3);
    pen.setCosmetic(true);
    pen.setCapStyle(Qt::RoundCap);
    for (const auto& w : walls_) {
        auto* line = addLine(w.a.x(), w.a.y(), w.b.x(), w.b.y(), pen);
        line->setZValue(10);
        wallItems_.push_back(line);
    }
    // Places are cell centres of one grid: its lower corner and size from their extent.
    if (!places_.empty()) {
        Eigen::Vector2d lo = places_.front(), hi = places_.front();
        for (const auto& p : places_)
            lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
        origin_ = lo - Eigen::Vector2d::Constant(step_ / 2);
        columns_ = int(std::lround((hi.x() - lo.x()) / step_)) + 1;
        rows_ = int(std::lround((hi.y() - lo.y()) / step_)) + 1;
    } else {
        columns_ = rows_ = 0;
    }
    heat_->setPos(origin_.x(), origin_.y());
    heat_->setTransform(QTransform::fromScale(step_, step_));
    // The building and room for the codes' labels: fixed, so that edits never scroll the view.
    QRectF box;
    for (const auto* w : wallItems_)
        box |= w->sceneBoundingRect();
    setSceneRect(box.adjusted(-1.5, -1.5, 1.5, 1.5));
    setCodes(codes_, {}, vis_, k_);
}

void CoverageScene::setCodes(const std::vector<PlacedCode>& codes,
                             const std::vector<QString>& labels, const CodeVisibility& vis, int k) {
    for (auto* item : items_)
        delete item;
    items_.clear();
    codes_ = codes;
    vis_ = vis;
    k_ = std::max(1, k);
    for (size_t i = 0; i < codes_.size(); ++i) {
        auto* item = new PlacementCodeItem(int(i), codes_[i],
                                           i < labels.size() ? labels[i] : QString(), this);
        addItem(item);
        items_.push_back(item);
    }
    counts_ = coverageCounts(walls_, places_, codes_, vis_);
    paintHeat();
}

double CoverageScene::coverage() const {
    if (counts_.empty())
        return 1.0;
    const auto covered =
        std::count_if(counts_.begin(), counts_.end(), [this](int n) { return n >= k_; });
    return double(covered) / double(counts_.size());
}

std::optional<PlacedCode> CoverageScene::snap(const QPointF& p) const {
    return snapToWall(walls_, Eigen::Vector2d(p.x(), p.y()));
}

void CoverageScene::previewMove(int index, const PlacedCode& code) {
    if (index < 0 || size_t(index) >= codes_.size())
        return;
    std::vector<PlacedCode> trial = codes_;
    trial[size_t(index)] = code;
    counts_ = coverageCounts(walls_, places_, trial, vis_);
    paintHeat();
}

void CoverageScene::finishMove(int index, const PlacedCode& to) {
    // Queued: the owner's edit rebuilds the items, this one among them, whose release
    // handler is still running.
    QTimer::singleShot(0, this, [this, index, to] { emit codeMoveRequested(index, to); });
}

void CoverageScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) {
    if (event->button() == Qt::LeftButton)
        if (const auto s = snap(event->scenePos());
            s &&
            (s->position - Eigen::Vector2d(event->scenePos().x(), event->scenePos().y())).norm() <
                0.6) {
            emit codeAddRequested(*s);
            event->accept();
            return;
        }
    QGraphicsScene::mouseDoubleClickEvent(event);
}

void CoverageScene::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        std::vector<int> picked;
        for (auto* item : items_)
            if (item->isSelected())
                picked.push_back(item->index());
        if (!picked.empty()) {
            emit codesRemoveRequested(picked);
            event->accept();
            return;
        }
    }
    QGraphicsScene::keyPressEvent(event);
}

void CoverageScene::paintHeat() {
    if (columns_ <= 0 || rows_ <= 0) {
        heat_->setPixmap(QPixmap());
        emit coverageChanged(coverage());
        return;
    }
    QImage img(columns_, rows_, QImage::Format_ARGB32);
    img.fill(Qt::transparent);
    for (size_t p = 0; p < places_.size(); ++p) {
        const int i = int(std::lround((places_[p].x() - origin_.x()) / step_ - 0.5));
        const int j = int(std::lround((places_[p].y() - origin_.y()) / step_ - 0.5));
        if (i >= 0 && j >= 0 && i < columns_ && j < rows_)
            img.setPixelColor(i, j, coverageColor(counts_[p], k_));
    }
    heat_->setPixmap(QPixmap::fromImage(img));
    emit coverageChanged(coverage());
}

} // namespace waymark::widgets
