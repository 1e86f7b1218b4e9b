#include "route_models.hpp"

#include <QLocale>

namespace waymark::widgets {

namespace {
QString metres(double v) {
    return QLocale().toString(v, 'f', 2);
}
QString point(const Eigen::Vector2d& p) {
    return QStringLiteral("(%1, %2)").arg(metres(p.x()), metres(p.y()));
}
} // namespace

// --- RouteTableModel

RouteTableModel::RouteTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void RouteTableModel::setRoute(const Route* route) {
    std::vector<Waypoint> next = route ? route->waypoints : std::vector<Waypoint>{};
    if (next.size() == waypoints_.size()) {
        waypoints_ = std::move(next);
        if (!waypoints_.empty())
            emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
        return;
    }
    beginResetModel();
    waypoints_ = std::move(next);
    endResetModel();
}

int RouteTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(waypoints_.size());
}

int RouteTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant RouteTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const Waypoint& w = waypoints_[static_cast<size_t>(index.row())];
    if (role == Qt::DisplayRole || role == Qt::EditRole) {
        switch (index.column()) {
        case Number:
            return index.row() + 1;
        case Light:
            return QString::fromStdString(w.light);
        case Instance:
            return w.instance ? QString::fromStdString(*w.instance) : tr("(any)");
        case OffsetX:
            return role == Qt::EditRole ? QVariant(w.offset.x()) : metres(w.offset.x());
        case OffsetY:
            return role == Qt::EditRole ? QVariant(w.offset.y()) : metres(w.offset.y());
        }
    }
    if (role == Qt::TextAlignmentRole && index.column() != Light && index.column() != Instance)
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

QVariant RouteTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Number:
        return tr("#");
    case Light:
        return tr("Light");
    case Instance:
        return tr("Instance");
    case OffsetX:
        return tr("Offset x (m)");
    case OffsetY:
        return tr("Offset y (m)");
    }
    return {};
}

Qt::ItemFlags RouteTableModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.column() == OffsetX || index.column() == OffsetY)
        f |= Qt::ItemIsEditable;
    return f;
}

bool RouteTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !index.isValid() || index.row() >= rowCount())
        return false;
    if (index.column() != OffsetX && index.column() != OffsetY)
        return false;
    bool ok = false;
    double v = value.toDouble(&ok);
    if (!ok)
        v = QLocale().toDouble(value.toString(), &ok);
    if (!ok || !std::isfinite(v) || std::abs(v) > 1000.0)
        return false;
    const Waypoint& w = waypoints_[static_cast<size_t>(index.row())];
    QPointF offset(w.offset.x(), w.offset.y());
    if (index.column() == OffsetX)
        offset.setX(v);
    else
        offset.setY(v);
    emit offsetEditRequested(index.row(), offset);
    return true;
}

// --- MissionStepsModel

MissionStepsModel::MissionStepsModel(QObject* parent) : QAbstractTableModel(parent) {}

void MissionStepsModel::setMission(const Mission* mission) {
    beginResetModel();
    steps_ = mission ? mission->steps : std::vector<MissionStep>{};
    endResetModel();
}

int MissionStepsModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(steps_.size());
}

int MissionStepsModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant MissionStepsModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount() || role != Qt::DisplayRole)
        return {};
    const MissionStep& step = steps_[static_cast<size_t>(index.row())];
    if (index.column() == Number)
        return index.row() + 1;
    if (const auto* s = std::get_if<SegmentStep>(&step)) {
        switch (index.column()) {
        case Kind:
            return tr("segment");
        case From:
            return point(s->from);
        case To:
            return point(s->to);
        case Landmarks: {
            QStringList names;
            for (const auto& l : s->lights)
                names << QString::fromStdString(l);
            return names.join(QStringLiteral(", "));
        }
        }
    } else if (const auto* j = std::get_if<JumpStep>(&step)) {
        switch (index.column()) {
        case Kind:
            return tr("jump");
        case From:
            return QString::fromStdString(j->from_light);
        case To:
            return QString::fromStdString(j->to_light);
        case Landmarks:
            return tr("rotation %1°").arg(QLocale().toString(j->rotation * 180.0 / M_PI, 'f', 1));
        }
    }
    return {};
}

QVariant MissionStepsModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Number:
        return tr("#");
    case Kind:
        return tr("Step");
    case From:
        return tr("From");
    case To:
        return tr("To");
    case Landmarks:
        return tr("Landmarks");
    }
    return {};
}

} // namespace waymark::widgets
