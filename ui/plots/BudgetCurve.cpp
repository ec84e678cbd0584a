// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/BudgetCurve.h"

#include <map>
#include <set>

namespace dtf::ui {

namespace {
/// A method as the curve draws it: a variant with its budget left out.
core::DesignVariant line(core::DesignVariant v) {
    v.budget = {};
    return v;
}
} // namespace

bool BudgetCurve::applies(const core::ResultsTable& results, const std::string& mission) {
    std::set<long long> budgets;
    for (const core::DesignVariant& v : results.variants()) {
        if (v.method != core::DesignMethod::Manual && !results.designs(mission, v).empty()) {
            budgets.insert(v.budget.experimentsPerRace);
        }
    }
    return budgets.size() > 1;
}

BudgetCurve::BudgetCurve(const core::ResultsTable& results, const std::string& mission, QWidget* parent)
    : Figure(parent) {
    setTitle(tr("Median L2 against the race budget, mission %1").arg(QString::fromStdString(mission)));
    csv_ = QStringLiteral("mission,method,warm_start,iterations,experiments_per_race,n,median,q1,q3\n");
    // method -> budget -> statistics, budgets in increasing order
    std::map<core::DesignVariant, std::map<long long, core::BoxStatistics>> curves;
    std::map<core::DesignVariant, core::DesignVariant> any; // a variant of each line, for its name
    for (const core::DesignVariant& v : results.variants()) {
        const std::vector<double> l2 = results.l2(mission, v);
        if (v.method == core::DesignMethod::Manual || l2.empty()) {
            continue;
        }
        curves[line(v)][v.budget.experimentsPerRace] = core::BoxStatistics::of(l2);
        any.emplace(line(v), v);
        const core::BoxStatistics s = core::BoxStatistics::of(l2);
        csv_ += QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8,%9\n")
                    .arg(QString::fromStdString(mission), QString::fromUtf8(core::methodKey(v.method).data()),
                         v.warmStart ? QStringLiteral("true") : QStringLiteral("false"))
                    .arg(v.budget.iterations)
                    .arg(v.budget.experimentsPerRace)
                    .arg(s.n)
                    .arg(s.median, 0, 'g', 10)
                    .arg(s.q1, 0, 'g', 10)
                    .arg(s.q3, 0, 'g', 10);
    }
    double top = 0.0, low = 1e18, high = 0.0;
    for (const auto& [method, points] : curves) {
        QCPGraph* g = addGraph();
        g->setName(QString::fromStdString(core::methodLabel(method.method, method.warmStart)));
        const QColor c = variantColour(method);
        g->setPen(QPen(c, 2.0));
        g->setScatterStyle(QCPScatterStyle(variantMarker(method), c, 8));
        auto* bars = new QCPErrorBars(xAxis, yAxis);
        bars->removeFromLegend();
        bars->setDataPlottable(g);
        bars->setPen(QPen(c, 1.2));
        QVector<double> below, above;
        for (const auto& [budget, s] : points) {
            g->addData(static_cast<double>(budget), s.median);
            below << s.median - s.q1;
            above << s.q3 - s.median;
            top = std::max(top, s.q3);
            low = std::min(low, static_cast<double>(budget));
            high = std::max(high, static_cast<double>(budget));
        }
        bars->setData(below, above);
    }
    QSharedPointer<QCPAxisTickerLog> ticker(new QCPAxisTickerLog);
    xAxis->setScaleType(QCPAxis::stLogarithmic);
    xAxis->setTicker(ticker);
    xAxis->setRange(low > high ? 1.0 : low / 1.5, low > high ? 10.0 : high * 1.5);
    xAxis->setLabel(tr("experiments per race (log scale); the bars span the quartiles"));
    yAxis->setLabel(tr("median L2 on fresh seeds"));
    yAxis->setRange(0.0, top > 0.0 ? top * 1.1 : 1.0);
    legend->setVisible(true);
    axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
}

QString BudgetCurve::csv() const {
    return csv_;
}

} // namespace dtf::ui
