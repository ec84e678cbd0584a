// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/SeedStripPlot.h"

#include <algorithm>

namespace dtf::ui {

SeedStripPlot::SeedStripPlot(QWidget* parent) : Figure(parent) {
    setTitle(tr("Per seed"));
    yAxis->setLabel(tr("distance"));
    // The legend in a row under the title: inside the axes it covered the points.
    legend->setVisible(true);
    legend->setFont(QFont(font().family(), 7));
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    legend->setWrap(1); // one entry a row: two a row were cut off in a narrow panel
    legend->setBorderPen(Qt::NoPen);
    legend->setIconSize(12, 10);
    plotLayout()->insertRow(1);
    plotLayout()->addElement(1, 0, legend);
    plotLayout()->setRowStretchFactor(1, 0.001);
    clear();
}

void SeedStripPlot::clear() {
    clearPlottables();
    clearItems();
    clearTips();
    strips_.clear();
    csv_ = QStringLiteral("measure,seed,value\n");
    replot(QCustomPlot::rpQueuedReplot);
}

int SeedStripPlot::pointCount(int measure) const {
    return measure >= 0 && measure < static_cast<int>(strips_.size())
               ? strips_[static_cast<std::size_t>(measure)]->data()->size()
               : 0;
}

void SeedStripPlot::setScores(const SeedScores& scores, const core::DesignScore& own) {
    clear();
    const auto& seeds = scores.evaluation.seeds;
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    QCPGraph* pooled = addGraph();
    pooled->setName(tr("all %1 seeds (dtf evaluate)").arg(seeds.size()));
    pooled->setLineStyle(QCPGraph::lsNone);
    pooled->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssPlus, QColor(200, 30, 30), 16));
    QCPGraph* design = addGraph();
    design->setName(tr("own score (%1 seeds)").arg(own.runs));
    design->setLineStyle(QCPGraph::lsNone);
    design->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDiamond, Qt::black, QColor(255, 200, 0), 11));
    QCPGraph* meanBars = addGraph();
    meanBars->setName(tr("per seed: mean, quartiles"));
    meanBars->setLineStyle(QCPGraph::lsNone);
    meanBars->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QColor(31, 119, 180), 9));
    auto* bars = new QCPErrorBars(xAxis, yAxis);
    bars->removeFromLegend();
    bars->setDataPlottable(meanBars);
    bars->setPen(QPen(QColor(31, 119, 180), 1.5));
    double top = 0.0;
    for (std::size_t k = 0; k < scores.measures.size(); ++k) {
        const SeedScores::Measure& m = scores.measures[k];
        const double x = static_cast<double>(k + 1);
        ticker->addTick(x, QString::fromStdString(m.name));
        QCPGraph* strip = addGraph();
        strip->removeFromLegend();
        strip->setLineStyle(QCPGraph::lsNone);
        strip->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(90, 90, 90, 110), 5));
        strips_.push_back(strip);
        for (std::size_t i = 0; i < m.seeds.size(); ++i) {
            // Spread over a band left of the bar, evenly by rank of the seed: no random jitter to redraw.
            const double dx = -0.32 + 0.22 * static_cast<double>(i % 23) / 22.0;
            strip->addData(x + dx, m.seeds[i]);
            const std::uint64_t seed = i < seeds.size() ? seeds[i] : 0;
            addPointTip(x + dx, m.seeds[i],
                        tr("%1 on seed %2 (run %3): %4")
                            .arg(QString::fromStdString(m.name))
                            .arg(seed)
                            .arg(i + 1)
                            .arg(m.seeds[i], 0, 'f', 4));
            csv_ += QStringLiteral("%1,%2,%3\n")
                        .arg(csvField(QString::fromStdString(m.name)))
                        .arg(seed)
                        .arg(m.seeds[i], 0, 'g', 10);
            top = std::max(top, m.seeds[i]);
        }
        meanBars->addData(x, m.mean);
        bars->addData(m.mean - m.box.q1, m.box.q3 - m.mean);
        addPointTip(x, m.mean,
                    tr("%1 per seed: mean %2, sd %3, median %4, quartiles %5 to %6")
                        .arg(QString::fromStdString(m.name))
                        .arg(m.mean, 0, 'f', 4)
                        .arg(m.sd, 0, 'f', 4)
                        .arg(m.box.median, 0, 'f', 4)
                        .arg(m.box.q1, 0, 'f', 4)
                        .arg(m.box.q3, 0, 'f', 4));
        pooled->addData(x + 0.15, m.pooled);
        addPointTip(x + 0.15, m.pooled,
                    tr("%1 of the mean features over %2 seeds (dtf evaluate): %3")
                        .arg(QString::fromStdString(m.name))
                        .arg(seeds.size())
                        .arg(m.pooled, 0, 'f', 4));
        const bool isL2 = k + 1 == scores.measures.size();
        const double mine = isL2 ? own.l2 : (k < own.distances.size() ? own.distances[k] : -1.0);
        if (mine >= 0.0) {
            design->addData(x + 0.3, mine);
            addPointTip(x + 0.3, mine,
                        tr("%1 of the design's own score on %2 seeds: %3")
                            .arg(QString::fromStdString(m.name))
                            .arg(own.runs)
                            .arg(mine, 0, 'f', 4));
            top = std::max(top, mine);
        }
        top = std::max({top, m.pooled, m.box.q3});
    }
    xAxis->setTicker(ticker);
    xAxis->setSubTicks(false);
    xAxis->grid()->setVisible(false);
    xAxis->setRange(0.4, static_cast<double>(scores.measures.size()) + 0.6);
    yAxis->setRange(0.0, top > 0.0 ? top * 1.08 : 1.0);
    replot(QCustomPlot::rpQueuedReplot);
}

QString SeedStripPlot::csv() const {
    return csv_;
}

} // namespace dtf::ui
