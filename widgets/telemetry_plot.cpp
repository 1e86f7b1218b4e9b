#include "telemetry_plot.hpp"

#include <QVBoxLayout>

#include <qcustomplot.h>

namespace waymark::widgets {

QString plotLibraryVersion() {
    return QStringLiteral(QCUSTOMPLOT_VERSION_STR);
}

struct TelemetryPlot::Impl {
    QCustomPlot* plot = nullptr;
    QCPGraph* error = nullptr;
    QCPGraph* corrections = nullptr;
    QCPGraph* speed = nullptr;
    double window = 300.0;
    int samples = 0;
};

TelemetryPlot::TelemetryPlot(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>()) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    d_->plot = new QCustomPlot(this);
    layout->addWidget(d_->plot);
    QCustomPlot* p = d_->plot;
    p->setMinimumHeight(140);
    p->xAxis->setLabel(tr("robot time (s)"));
    p->yAxis->setLabel(tr("m, m/s"));
    p->yAxis2->setVisible(true);
    p->yAxis2->setLabel(tr("corrections"));
    d_->error = p->addGraph(p->xAxis, p->yAxis);
    d_->error->setName(tr("pose error (m)"));
    d_->error->setPen(QPen(QColor(220, 60, 30), 1.5));
    d_->speed = p->addGraph(p->xAxis, p->yAxis);
    d_->speed->setName(tr("speed (m/s)"));
    d_->speed->setPen(QPen(QColor(30, 110, 220), 1.5));
    d_->corrections = p->addGraph(p->xAxis, p->yAxis2);
    d_->corrections->setName(tr("corrections"));
    d_->corrections->setPen(QPen(QColor(20, 150, 60), 1.5));
    d_->corrections->setLineStyle(QCPGraph::lsStepLeft);
    p->legend->setVisible(true);
    QFont f = p->legend->font();
    f.setPointSizeF(8);
    p->legend->setFont(f);
    p->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
    p->xAxis->setRange(0, 10);
    p->yAxis->setRange(0, 1);
    p->yAxis2->setRange(0, 5);
}

TelemetryPlot::~TelemetryPlot() = default;

void TelemetryPlot::setWindow(double seconds) {
    d_->window = seconds;
}

int TelemetryPlot::sampleCount() const {
    return d_->samples;
}

void TelemetryPlot::clear() {
    d_->error->data()->clear();
    d_->speed->data()->clear();
    d_->corrections->data()->clear();
    d_->samples = 0;
    d_->plot->replot(QCustomPlot::rpQueuedReplot);
}

void TelemetryPlot::addSample(double t, std::optional<double> poseErrorM, double corrections,
                              double speed) {
    if (poseErrorM)
        d_->error->addData(t, *poseErrorM);
    d_->speed->addData(t, speed);
    d_->corrections->addData(t, corrections);
    ++d_->samples;
    const double from = t - d_->window;
    d_->error->data()->removeBefore(from);
    d_->speed->data()->removeBefore(from);
    d_->corrections->data()->removeBefore(from);
    d_->samples = d_->speed->data()->size();
    d_->plot->xAxis->setRange(std::max(0.0, from), std::max(t, 10.0));
    bool found = false;
    QCPRange e = d_->error->data()->valueRange(found);
    QCPRange s = d_->speed->data()->valueRange(found);
    const double top = std::max({0.5, e.upper, s.upper}) * 1.15;
    d_->plot->yAxis->setRange(0, top);
    d_->plot->yAxis2->setRange(0, std::max(5.0, corrections * 1.2));
    d_->plot->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace waymark::widgets
