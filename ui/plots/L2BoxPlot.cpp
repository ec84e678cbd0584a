// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/L2BoxPlot.h"

#include "ui/plots/NotchedBoxPlot.h"

namespace dtf::ui {

using core::BoxStatistics;

L2BoxPlot::L2BoxPlot(const core::ResultsTable& results, QWidget* parent) : Figure(parent) {
    setTitle(tr("L2 distance to the demonstrations (lower is better)"));
    const std::vector<std::string> missions = results.missions();
    const auto methods = results.variants();
    const double slot = 0.8 / std::max<std::size_t>(1, methods.size());
    csv_ = QStringLiteral(
        "mission,method,n,lower_whisker,q1,median,q3,upper_whisker,notch_low,notch_high,values\n");
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    double top = 0.0;
    int fewest = 0; // designs in the smallest box whose notch passes its hinges
    for (std::size_t mi = 0; mi < methods.size(); ++mi) {
        auto* box = new NotchedBoxPlot(xAxis, yAxis);
        box->setName(QString::fromStdString(results.label(methods[mi])));
        const QColor c = variantColour(methods[mi]);
        box->setPen(QPen(c.darker(150), 1.2));
        box->setBrush(QColor(c.red(), c.green(), c.blue(), 110));
        box->setMedianPen(QPen(Qt::black, 2.0));
        box->setWhiskerPen(QPen(c.darker(150), 1.0));
        box->setWidth(slot * 0.8);
        box->setOutlierStyle(QCPScatterStyle(variantMarker(methods[mi]), c.darker(150), 6));
        for (std::size_t k = 0; k < missions.size(); ++k) {
            const std::vector<double> values = results.l2(missions[k], methods[mi]);
            if (values.empty()) {
                continue;
            }
            const double key = static_cast<double>(k + 1) - 0.4 + slot * (static_cast<double>(mi) + 0.5);
            const BoxStatistics s = BoxStatistics::of(values);
            box->addBox(key, s);
            const QString who = tr("mission %1, %2")
                                    .arg(QString::fromStdString(missions[k]),
                                         QString::fromStdString(results.label(methods[mi])));
            addAreaTip(QCPRange(key - slot * 0.4, key + slot * 0.4), QCPRange(s.lowerWhisker, s.upperWhisker),
                       tr("%1: %2 designs, median L2 %3, quartiles %4 to %5")
                           .arg(who)
                           .arg(s.n)
                           .arg(s.median, 0, 'f', 3)
                           .arg(s.q1, 0, 'f', 3)
                           .arg(s.q3, 0, 'f', 3));
            // The points drawn are the outliers; each names its design.
            for (const core::DesignRecord* d : results.designs(missions[k], methods[mi])) {
                if (std::find(s.outliers.begin(), s.outliers.end(), d->l2) != s.outliers.end()) {
                    addPointTip(key, d->l2,
                                tr("%1, design %2: L2 %3").arg(who).arg(d->design).arg(d->l2, 0, 'f', 3));
                }
            }
            if (s.notchLow < s.q1 || s.notchHigh > s.q3) {
                fewest = fewest == 0 ? s.n : std::min(fewest, s.n);
            }
            top = std::max(
                {top, s.upperWhisker, s.notchHigh,
                 s.outliers.empty() ? 0.0 : *std::max_element(s.outliers.begin(), s.outliers.end())});
            QStringList all;
            for (double v : values) {
                all << QString::number(v, 'g', 10);
            }
            csv_ += QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8,%9,%10,%11\n")
                        .arg(QString::fromStdString(missions[k]),
                             QString::fromStdString(results.key(methods[mi])))
                        .arg(s.n)
                        .arg(s.lowerWhisker, 0, 'g', 10)
                        .arg(s.q1, 0, 'g', 10)
                        .arg(s.median, 0, 'g', 10)
                        .arg(s.q3, 0, 'g', 10)
                        .arg(s.upperWhisker, 0, 'g', 10)
                        .arg(s.notchLow, 0, 'g', 10)
                        .arg(s.notchHigh, 0, 'g', 10)
                        .arg(csvField(all.join(' ')));
        }
        boxes_.emplace_back(methods[mi], box);
    }
    for (std::size_t k = 0; k < missions.size(); ++k) {
        ticker->addTick(static_cast<double>(k + 1), QString::fromStdString(missions[k]));
    }
    xAxis->setTicker(ticker);
    xAxis->setSubTicks(false);
    xAxis->setTickLength(0, 4);
    xAxis->setRange(0.4, static_cast<double>(missions.size()) + 0.6);
    xAxis->setLabel(tr("mission"));
    yAxis->setLabel(tr("L2"));
    yAxis->setRange(0.0, top > 0.0 ? top * 1.08 : 1.0);
    xAxis->grid()->setVisible(false);
    // The legend in one row between the title and the axes: inside them it hid the boxes of the last
    // missions, whichever corner it took.
    legend->setVisible(true);
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    legend->setBorderPen(Qt::NoPen);
    plotLayout()->insertRow(1);
    plotLayout()->addElement(1, 0, legend);
    plotLayout()->setRowStretchFactor(1, 0.001);
    // As R's boxplot warns: with few designs the notch (1.58 IQR / sqrt(n)) reaches past the box.
    if (fewest > 0) {
        notchWarning_ =
            tr("Notches wider than the box: too few designs (%1 in the smallest such box)").arg(fewest);
        auto* note = new QCPTextElement(this, notchWarning_, QFont(font().family(), 9));
        note->setTextColor(QColor(150, 60, 0));
        plotLayout()->addElement(plotLayout()->rowCount(), 0, note);
        plotLayout()->setRowStretchFactor(plotLayout()->rowCount() - 1, 0.001);
    }
}

QString L2BoxPlot::csv() const {
    return csv_;
}

NotchedBoxPlot* L2BoxPlot::boxes(const core::DesignVariant& v) const {
    for (const auto& [variant, box] : boxes_) {
        if (variant == v) {
            return box;
        }
    }
    return nullptr;
}

NotchedBoxPlot* L2BoxPlot::boxes(core::DesignMethod m) const {
    for (const auto& [variant, box] : boxes_) {
        if (variant.method == m) {
            return box;
        }
    }
    return nullptr;
}

} // namespace dtf::ui
