#pragma once

#include <QDockWidget>

class QComboBox;
class QLineEdit;
class QTableView;

namespace waymark::widgets {
class RouteTableModel;
} // namespace waymark::widgets

namespace waymark::studio {

class ProjectDocument;

// The route dock: the project's routes (pick, rename, add) and the current route's waypoints
// (offsets edited in the table, reordered, deleted). It follows the document by itself; every
// change is the document's undoable edit.
class RouteDock : public QDockWidget {
    Q_OBJECT
  public:
    explicit RouteDock(ProjectDocument* doc, QWidget* parent = nullptr);

    QTableView* table() const { return table_; }

  private:
    void refresh();
    // Returns the selected waypoint row, -1 when none is selected.
    int selectedRow() const;

    ProjectDocument* doc_;
    widgets::RouteTableModel* model_;
    QTableView* table_;
    QComboBox* combo_;
    QLineEdit* name_;
};

} // namespace waymark::studio
