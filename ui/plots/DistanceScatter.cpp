// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/DistanceScatter.h"

namespace dtf::ui {

DistanceScatter::DistanceScatter(const core::ResultsTable& results, const std::string& mission,
                                 QWidget* parent)
    : Figure(parent) {
    setTitle(
        tr("Distance to each sub-mission's demonstrations, mission %1").arg(QString::fromStdString(mission)));
    csv_ = QStringLiteral("mission,method,design,d1,d2,l2\n");
    double top = 0.0;
    QStringList subs;
    for (const core::DesignVariant& m : results.variants()) {
        const auto designs = results.designs(mission, m);
        if (designs.empty()) {
            continue;
        }
        QCPGraph* g = addGraph();
        g->setName(QString::fromStdString(results.label(m)));
        g->setLineStyle(QCPGraph::lsNone);
        const QColor c = variantColour(m);
        g->setScatterStyle(
            QCPScatterStyle(variantMarker(m), c.darker(130), QColor(c.red(), c.green(), c.blue(), 120), 9));
        for (const core::DesignRecord* d : designs) {
            if (d->distances.size() < 2) {
                continue;
            }
            g->addData(d->distances[0], d->distances[1]);
            addPointTip(d->distances[0], d->distances[1],
                        tr("mission %1, %2, design %3: d₁ %4, d₂ %5, L2 %6")
                            .arg(QString::fromStdString(mission), QString::fromStdString(results.label(m)))
                            .arg(d->design)
                            .arg(d->distances[0], 0, 'f', 3)
                            .arg(d->distances[1], 0, 'f', 3)
                            .arg(d->l2, 0, 'f', 3));
            top = std::max({top, d->distances[0], d->distances[1]});
            csv_ += QStringLiteral("%1,%2,%3,%4,%5,%6\n")
                        .arg(QString::fromStdString(mission), QString::fromStdString(results.key(m)))
                        .arg(d->design)
                        .arg(d->distances[0], 0, 'g', 10)
                        .arg(d->distances[1], 0, 'g', 10)
                        .arg(d->l2, 0, 'g', 10);
            if (subs.isEmpty() && d->subMissions.size() >= 2) {
                subs << QString::fromStdString(d->subMissions[0])
                     << QString::fromStdString(d->subMissions[1]);
            }
        }
    }
    if (subs.isEmpty()) {
        subs << QStringLiteral("1") << QStringLiteral("2");
    }
    xAxis->setLabel(tr("d₁: distance to sub-mission %1").arg(subs[0]));
    yAxis->setLabel(tr("d₂: distance to sub-mission %1").arg(subs[1]));
    const double r = top > 0.0 ? top * 1.1 : 1.0;
    xAxis->setRange(0.0, r);
    yAxis->setRange(0.0, r);
    legend->setVisible(true);
    axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
}

QString DistanceScatter::csv() const {
    return csv_;
}

} // namespace dtf::ui
