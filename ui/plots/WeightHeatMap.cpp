// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/WeightHeatMap.h"

#include <cmath>

namespace dtf::ui {

using core::DesignMethod;

WeightHeatMap::WeightHeatMap(const core::ResultsTable& results, const std::string& mission,
                             const std::vector<std::string>& featureLabels, QWidget* parent)
    : Figure(parent), labels_(featureLabels), mission_(QString::fromStdString(mission)) {
    setTitle(tr("Learned weights, mission %1").arg(mission_));
    // Rows top to bottom as in the paper: each method's w1 then w2 (drawn bottom-up, so built reversed).
    std::vector<std::pair<QString, std::vector<double>>> top;
    for (const core::DesignVariant& m : results.variants()) {
        if (m.method == DesignMethod::Manual) {
            continue;
        }
        std::vector<std::vector<double>> sum;
        int n = 0;
        for (const core::DesignRecord* d : results.designs(mission, m)) {
            const auto w = d->keptWeights();
            if (w.empty()) {
                continue;
            }
            if (sum.empty()) {
                sum.assign(w.size(), std::vector<double>(w[0].size(), 0.0));
            }
            for (std::size_t s = 0; s < w.size() && s < sum.size(); ++s) {
                for (std::size_t f = 0; f < w[s].size() && f < sum[s].size(); ++f) {
                    sum[s][f] += w[s][f];
                }
            }
            ++n;
        }
        const std::vector<std::string> subs = results.designs(mission, m).empty()
                                                  ? std::vector<std::string>{}
                                                  : results.designs(mission, m)[0]->subMissions;
        for (std::size_t s = 0; s < sum.size(); ++s) {
            for (double& v : sum[s]) {
                v /= n;
            }
            const QString sub = s < subs.size() ? QString::fromStdString(subs[s]) : QString::number(s + 1);
            top.emplace_back(QStringLiteral("%1  w%2 (%3)")
                                 .arg(QString::fromStdString(results.label(m)))
                                 .arg(s + 1)
                                 .arg(sub),
                             sum[s]);
        }
    }
    rows_.assign(top.rbegin(), top.rend());
    const int features =
        rows_.empty() ? static_cast<int>(featureLabels.size()) : static_cast<int>(rows_[0].second.size());

    map_ = new QCPColorMap(xAxis, yAxis);
    map_->data()->setSize(std::max(1, features), std::max<int>(1, static_cast<int>(rows_.size())));
    map_->data()->setRange(QCPRange(1, std::max(2, features)),
                           QCPRange(0, std::max<double>(1.0, static_cast<double>(rows_.size()) - 1)));
    double extreme = 1e-9;
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        for (int f = 0; f < features && f < static_cast<int>(rows_[r].second.size()); ++f) {
            map_->data()->setCell(f, static_cast<int>(r), rows_[r].second[static_cast<std::size_t>(f)]);
            extreme = std::max(extreme, std::abs(rows_[r].second[static_cast<std::size_t>(f)]));
        }
    }
    QCPColorGradient diverging;
    diverging.setColorStopAt(0.0, QColor(33, 102, 172));
    diverging.setColorStopAt(0.25, QColor(146, 197, 222));
    diverging.setColorStopAt(0.5, QColor(247, 247, 247));
    diverging.setColorStopAt(0.75, QColor(253, 184, 99));
    diverging.setColorStopAt(1.0, QColor(230, 97, 1));
    map_->setInterpolate(false);
    auto* scale = new QCPColorScale(this);
    plotLayout()->addElement(1, 1, scale);
    scale->setType(QCPAxis::atRight);
    scale->axis()->setLabel(tr("weight"));
    map_->setColorScale(scale); // the scale then owns the gradient and the range
    scale->setGradient(diverging);
    scale->setDataRange(QCPRange(-extreme, extreme)); // symmetric: white is zero
    auto* margins = new QCPMarginGroup(this);
    axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
    scale->setMarginGroup(QCP::msBottom | QCP::msTop, margins);

    // Row labels; feature groups of 20 (patches, then nearest peer) named at their middle.
    QSharedPointer<QCPAxisTickerText> rowsTicker(new QCPAxisTickerText);
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        rowsTicker->addTick(static_cast<double>(r), rows_[r].first);
    }
    yAxis->setTicker(rowsTicker);
    yAxis->setSubTicks(false);
    yAxis->setRange(-0.5, static_cast<double>(rows_.size()) - 0.5);
    QSharedPointer<QCPAxisTickerText> groups(new QCPAxisTickerText);
    for (int g = 0; g * 20 < features; ++g) {
        QString name = static_cast<std::size_t>(g * 20) < featureLabels.size()
                           ? QString::fromStdString(featureLabels[static_cast<std::size_t>(g * 20)])
                           : QString();
        name.chop(2); // "white disc 1" -> "white disc"
        groups->addTick(g * 20 + 10.5, name + QStringLiteral("\n(%1–%2)").arg(g * 20 + 1).arg(g * 20 + 20));
    }
    xAxis->setTicker(groups);
    xAxis->setSubTicks(false);
    xAxis->setRange(0.5, features + 0.5);
    xAxis->setLabel(tr("feature (each group sorted from the nearest robot to the farthest)"));
    xAxis->grid()->setVisible(false);
    yAxis->grid()->setVisible(false);
}

QString WeightHeatMap::csv() const {
    QString out = QStringLiteral("mission,row,feature,label,weight\n");
    for (auto r = rows_.rbegin(); r != rows_.rend(); ++r) {
        for (std::size_t f = 0; f < r->second.size(); ++f) {
            out += QStringLiteral("%1,%2,%3,%4,%5\n")
                       .arg(mission_, csvField(r->first))
                       .arg(f + 1)
                       .arg(csvField(f < labels_.size() ? QString::fromStdString(labels_[f]) : QString()))
                       .arg(r->second[f], 0, 'g', 10);
        }
    }
    return out;
}

} // namespace dtf::ui
