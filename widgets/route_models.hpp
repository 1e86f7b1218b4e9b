#pragma once

#include "route/route.hpp"

#include <QAbstractTableModel>
#include <QPointF>

namespace waymark::widgets {

// The waypoints of one route: #, light, instance, offset x, offset y. Offsets are editable, but
// the model does not change the route: setData emits offsetEditRequested and the owner applies
// it (as an undoable command) and then calls setRoute.
class RouteTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { Number, Light, Instance, OffsetX, OffsetY, ColumnCount };

    explicit RouteTableModel(QObject* parent = nullptr);

    // Shows a copy of `route` (nothing: no route).
    void setRoute(const Route* route);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

  signals:
    void offsetEditRequested(int row, QPointF offset);

  private:
    std::vector<Waypoint> waypoints_;
};

// The steps of a converted mission, read-only: #, kind, from, to, landmarks.
class MissionStepsModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { Number, Kind, From, To, Landmarks, ColumnCount };

    explicit MissionStepsModel(QObject* parent = nullptr);
    void setMission(const Mission* mission);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

  private:
    std::vector<MissionStep> steps_;
};

} // namespace waymark::widgets
