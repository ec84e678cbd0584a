// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/ExperimentFigures.h"

#include "core/features/FeatureMap.h"
#include "core/mission/Mission.h"
#include "ui/plots/BudgetCurve.h"
#include "ui/plots/ConvergencePlot.h"
#include "ui/plots/DistanceScatter.h"
#include "ui/plots/FigureExport.h"
#include "ui/plots/L2BoxPlot.h"
#include "ui/plots/WeightHeatMap.h"

#include <QDir>

namespace dtf::ui {

namespace {
std::vector<std::string> featureLabels(const core::ResultsTable& results, const std::string& mission) {
    const core::MissionGroup* g = results.group(mission);
    if (g != nullptr && !g->featureLabels.empty()) {
        return g->featureLabels;
    }
    // A table of an old results file knows no floor: the paper's.
    return core::FeatureMap::labels(core::Mission::paperTemplate().floor, core::Mission::kRobots);
}

/// A mission's label as part of a file name: "EA (edited 1)" -> "EA-edited-1".
QString fileNamePart(const std::string& label) {
    QString out;
    for (const QChar c : QString::fromStdString(label)) {
        if (c.isLetterOrNumber() || c == '_' || c == '-') {
            out += c;
        } else if (!out.endsWith('-')) {
            out += '-';
        }
    }
    while (out.endsWith('-')) {
        out.chop(1);
    }
    return out;
}

/// One convergence plot for a mission: the L2 estimate per iteration of every design, a line each, coloured
/// by method. DTF-2SO-seq's first loop is DTF-2SO's, point for point: drawn the same, one would hide the
/// other, so DTF-2SO's lines are wide and below, DTF-2SO-seq's dashed and narrow on top of them, and the
/// legend says so.
class MissionConvergence : public Figure {
public:
    MissionConvergence(const core::ResultsTable& results, const std::string& mission) {
        setTitle(QObject::tr("Convergence of each design, mission %1").arg(QString::fromStdString(mission)));
        csv_ = QStringLiteral("mission,method,design,step,loop,iteration,l2\n");
        bool both = false; // DTF-2SO and DTF-2SO-seq in one figure
        {
            bool two = false, seq = false;
            for (const core::DesignVariant& m : results.variants()) {
                two = two || (m.method == core::DesignMethod::TwoSo && !results.designs(mission, m).empty());
                seq =
                    seq || (m.method == core::DesignMethod::TwoSoSeq && !results.designs(mission, m).empty());
            }
            both = two && seq;
        }
        QCPLayer* below = layer(QStringLiteral("main"));
        addLayer(QStringLiteral("above"), below, QCustomPlot::limAbove);
        QCPLayer* above = layer(QStringLiteral("above"));
        for (const core::DesignVariant& m : results.variants()) {
            bool named = false;
            QString name = QString::fromStdString(results.label(m));
            QPen pen(variantColour(m), 1.5);
            QCPLayer* on = below;
            if (both && m.method == core::DesignMethod::TwoSo) {
                pen.setWidthF(4.0);
                name += QObject::tr(" (wide line)");
            } else if (both && m.method == core::DesignMethod::TwoSoSeq) {
                pen.setStyle(Qt::DashLine);
                on = above;
                name += QObject::tr(" (dashed, on top: its loop 1 is DTF-2SO's)");
            }
            for (const core::DesignRecord* d : results.designs(mission, m)) {
                if (d->iterations.empty()) {
                    continue;
                }
                // One line per loop: DTF-2SO's second loop measures another sub-mission, so it starts anew.
                QCPGraph* g = nullptr;
                int loop = 0;
                const auto line = [&] {
                    g = addGraph();
                    g->setLayer(on);
                    g->setPen(pen);
                    g->setScatterStyle(QCPScatterStyle(variantMarker(m), pen.color(), 5));
                    g->setName(name);
                    if (named) {
                        g->removeFromLegend();
                    }
                    named = true;
                };
                for (std::size_t i = 0; i < d->iterations.size(); ++i) {
                    const core::IterationRecord& it = d->iterations[i];
                    if (g == nullptr || it.loop != loop) {
                        loop = it.loop;
                        line();
                    }
                    g->addData(static_cast<double>(i), it.l2);
                    addPointTip(
                        static_cast<double>(i), it.l2,
                        QObject::tr("mission %1, %2, design %3\niteration %4 of loop %5: L2 estimate %6")
                            .arg(QString::fromStdString(mission), QString::fromStdString(results.label(m)))
                            .arg(d->design)
                            .arg(it.iteration)
                            .arg(it.loop)
                            .arg(it.l2, 0, 'f', 4));
                    csv_ += QStringLiteral("%1,%2,%3,%4,%5,%6,%7\n")
                                .arg(QString::fromStdString(mission), QString::fromStdString(results.key(m)))
                                .arg(d->design)
                                .arg(i)
                                .arg(it.loop)
                                .arg(it.iteration)
                                .arg(it.l2, 0, 'g', 10);
                }
            }
        }
        rescaleAxes();
        yAxis->setRange(0.0, std::max(1.0, yAxis->range().upper * 1.1));
        xAxis->setRange(-0.5, xAxis->range().upper + 0.5);
        xAxis->setLabel(
            QObject::tr("apprenticeship iteration (DTF-2SO: sub-mission 1's loop, then a new line for 2's)"));
        yAxis->setLabel(QObject::tr("L2 estimate"));
        legend->setVisible(true);
        legend->setIconSize(32, 12); // long enough to show a dash
    }
    QString csv() const override { return csv_; }

private:
    QString csv_;
};
} // namespace

std::vector<ExperimentFigures::Item> ExperimentFigures::build(const core::ResultsTable& results) {
    std::vector<Item> out;
    out.push_back({QStringLiteral("l2-boxplot"), std::make_unique<L2BoxPlot>(results)});
    for (const std::string& m : results.missions()) {
        const QString name = fileNamePart(m);
        out.push_back({QStringLiteral("weights-") + name,
                       std::make_unique<WeightHeatMap>(results, m, featureLabels(results, m))});
        out.push_back({QStringLiteral("scatter-") + name, std::make_unique<DistanceScatter>(results, m)});
        out.push_back(
            {QStringLiteral("convergence-") + name, std::make_unique<MissionConvergence>(results, m)});
        if (BudgetCurve::applies(results, m)) {
            out.push_back({QStringLiteral("budget-") + name, std::make_unique<BudgetCurve>(results, m)});
        }
    }
    return out;
}

QStringList ExperimentFigures::exportAll(const core::ResultsTable& results, const QString& folder,
                                         int formats, QSize pngSize) {
    if (!QDir().mkpath(folder)) {
        throw std::runtime_error("cannot create the folder " + folder.toStdString());
    }
    QStringList files;
    for (Item& item : build(results)) {
        files += FigureExport::write(*item.figure, QDir(folder).filePath(item.name), formats, pngSize);
    }
    return files;
}

} // namespace dtf::ui
