// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/ConvergencePlot.h"

#include <QFontMetrics>

#include <algorithm>

namespace dtf::ui {

ConvergencePlot::ConvergencePlot(QWidget* parent) : Figure(parent) {
    const auto graph = [this](const QString& name, QColor c, Qt::PenStyle style,
                              QCPScatterStyle::ScatterShape shape) {
        QCPGraph* g = addGraph();
        g->setName(name);
        g->setPen(QPen(c, 2.0, style));
        g->setScatterStyle(QCPScatterStyle(shape, c, 6));
        return g;
    };
    l2_ = graph(tr("L2"), Qt::black, Qt::SolidLine, QCPScatterStyle::ssDisc);
    d1_ = graph(tr("d₁"), QColor(31, 119, 180), Qt::SolidLine, QCPScatterStyle::ssCircle);
    d2_ = graph(tr("d₂"), QColor(255, 127, 14), Qt::SolidLine, QCPScatterStyle::ssTriangle);
    t1_ = graph(tr("margin t₁"), QColor(31, 119, 180), Qt::DashLine, QCPScatterStyle::ssCross);
    t2_ = graph(tr("margin t₂"), QColor(255, 127, 14), Qt::DashLine, QCPScatterStyle::ssCross);
    xAxis->setLabel(tr("apprenticeship iteration"));
    // The run panel's strip is too short for the whole label upright (it was cut at both ends): there the
    // axis says "distance", the legend's names say of what. Chosen after each layout, from the axis's height.
    const QString full = tr("distance in feature space");
    yAxis->setLabel(full);
    connect(this, &QCustomPlot::afterLayout, this, [this, full] {
        const int room = yAxis->axisRect()->height();
        yAxis->setLabel(QFontMetrics(yAxis->labelFont()).horizontalAdvance(full) <= room ? full
                                                                                         : tr("distance"));
    });
    // The legend beside the axes: the lines may be anywhere.
    legend->setVisible(true);
    legend->setFont(QFont(font().family(), 8));
    legend->setBorderPen(Qt::NoPen);
    plotLayout()->addElement(plotLayout()->rowCount() - 1, 1, legend);
    plotLayout()->setColumnStretchFactor(1, 0.001);
    QSharedPointer<QCPAxisTickerFixed> ticker(new QCPAxisTickerFixed);
    ticker->setTickStep(1.0);
    ticker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
    xAxis->setTicker(ticker);
    reset(tr("Convergence"));
}

void ConvergencePlot::reset(const QString& title) {
    setTitle(title);
    iterations_.clear();
    clearTips();
    for (QCPGraph* g : {l2_, d1_, d2_, t1_, t2_}) {
        g->data()->clear();
    }
    rescale();
}

void ConvergencePlot::addIteration(const core::IterationRecord& it) {
    iterations_.push_back(it);
    const double x = static_cast<double>(iterations_.size() - 1);
    const QString where = tr("%1\niteration %2 of loop %3").arg(title()).arg(it.iteration).arg(it.loop);
    const auto point = [&](QCPGraph* g, double v) {
        g->addData(x, v);
        addPointTip(x, v, tr("%1: %2 %3").arg(where, g->name()).arg(v, 0, 'f', 4));
    };
    point(l2_, it.l2);
    // DTF-2SO's loop k reports sub-mission k alone.
    const bool second = it.loop == 2 && it.distances.size() == 1;
    if (!it.distances.empty()) {
        point(second ? d2_ : d1_, it.distances[0]);
    }
    if (it.distances.size() > 1) {
        point(d2_, it.distances[1]);
    }
    if (!it.margins.empty()) {
        point(second ? t2_ : t1_, it.margins[0]);
    }
    if (it.margins.size() > 1) {
        point(t2_, it.margins[1]);
    }
    rescale();
}

bool ConvergencePlot::hasIteration(int loop, int iteration) const {
    return std::any_of(iterations_.begin(), iterations_.end(), [&](const core::IterationRecord& it) {
        return it.loop == loop && it.iteration == iteration;
    });
}

void ConvergencePlot::setIterations(const std::vector<core::IterationRecord>& its) {
    const QString t = title();
    reset(t);
    for (const auto& it : its) {
        addIteration(it);
    }
}

void ConvergencePlot::rescale() {
    // Without iterations there is nothing to scale: no ticks (a lone "0" under an empty plot reads as a
    // value), and a line that says why it is empty.
    const bool empty = iterations_.empty();
    for (QCPAxis* a : {xAxis, yAxis}) {
        a->setTicks(!empty);
        a->setTickLabels(!empty);
    }
    if (placeholder_ == nullptr) {
        placeholder_ = new QCPItemText(this);
        placeholder_->position->setType(QCPItemPosition::ptAxisRectRatio);
        placeholder_->position->setCoords(0.5, 0.5);
        placeholder_->setText(tr("No apprenticeship iteration yet"));
        placeholder_->setColor(Qt::gray);
    }
    placeholder_->setVisible(empty);
    rescaleAxes();
    xAxis->setRange(-0.5, std::max(1.0, static_cast<double>(iterations_.size())) - 0.5);
    const QCPRange y = yAxis->range();
    yAxis->setRange(0.0, std::max(1.0, y.upper * 1.1));
    replot(QCustomPlot::rpQueuedReplot);
}

QString ConvergencePlot::csv() const {
    QString out = QStringLiteral("step,loop,iteration,l2,distances,margins\n");
    for (std::size_t i = 0; i < iterations_.size(); ++i) {
        const auto& it = iterations_[i];
        QStringList d, t;
        for (double v : it.distances) {
            d << QString::number(v, 'g', 10);
        }
        for (double v : it.margins) {
            t << QString::number(v, 'g', 10);
        }
        out += QStringLiteral("%1,%2,%3,%4,%5,%6\n")
                   .arg(i)
                   .arg(it.loop)
                   .arg(it.iteration)
                   .arg(it.l2, 0, 'g', 10)
                   .arg(csvField(d.join(' ')), csvField(t.join(' ')));
    }
    return out;
}

} // namespace dtf::ui
