#include "route_dock.hpp"

#include "project_document.hpp"

#include "route_models.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

namespace waymark::studio {

RouteDock::RouteDock(ProjectDocument* doc, QWidget* parent)
    : QDockWidget(tr("Route"), parent), doc_(doc), model_(new widgets::RouteTableModel(this)) {
    setObjectName(QStringLiteral("routeDock"));
    table_ = new QTableView;
    table_->setObjectName(QStringLiteral("routeTable"));
    table_->setModel(model_);
    table_->verticalHeader()->hide();
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    combo_ = new QComboBox;
    name_ = new QLineEdit;
    name_->setPlaceholderText(tr("route name"));
    auto* addRoute = new QPushButton(tr("New route"));
    auto* up = new QPushButton(tr("Up"));
    auto* down = new QPushButton(tr("Down"));
    auto* del = new QPushButton(tr("Delete"));
    connect(combo_, &QComboBox::activated, doc_, &ProjectDocument::setCurrentRoute);
    connect(name_, &QLineEdit::editingFinished, this, [this] { doc_->renameRoute(name_->text()); });
    connect(addRoute, &QPushButton::clicked, this,
            [this] { doc_->addRoute(tr("Route %1").arg(doc_->routes().size() + 1)); });
    connect(up, &QPushButton::clicked, this, [this] {
        const int r = selectedRow();
        doc_->moveWaypoint(r, r - 1);
        if (r > 0)
            table_->selectRow(r - 1);
    });
    connect(down, &QPushButton::clicked, this, [this] {
        const int r = selectedRow();
        doc_->moveWaypoint(r, r + 1);
        if (r >= 0)
            table_->selectRow(r + 1);
    });
    connect(del, &QPushButton::clicked, this, [this] { doc_->deleteWaypoint(selectedRow()); });
    connect(model_, &widgets::RouteTableModel::offsetEditRequested, doc_,
            [this](int row, QPointF o) {
                doc_->setWaypointOffset(row, {o.x(), o.y()});
            });

    auto* panel = new QWidget;
    auto* vl = new QVBoxLayout(panel);
    vl->setContentsMargins(2, 2, 2, 2);
    auto* top = new QHBoxLayout;
    top->addWidget(combo_, 1);
    top->addWidget(name_, 1);
    top->addWidget(addRoute);
    vl->addLayout(top);
    vl->addWidget(table_, 1);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(up);
    bottom->addWidget(down);
    bottom->addWidget(del);
    bottom->addStretch(1);
    vl->addLayout(bottom);
    setWidget(panel);

    connect(doc_, &ProjectDocument::routesChanged, this, &RouteDock::refresh);
    refresh();
}

int RouteDock::selectedRow() const {
    const auto rows = table_->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : rows.front().row();
}

void RouteDock::refresh() {
    combo_->clear();
    for (const auto& r : doc_->routes())
        combo_->addItem(QString::fromStdString(r.name));
    combo_->setCurrentIndex(doc_->currentRouteIndex());
    const Route* route = doc_->currentRoute();
    name_->setText(route ? QString::fromStdString(route->name) : QString());
    name_->setEnabled(route != nullptr);
    model_->setRoute(route);
}

} // namespace waymark::studio
