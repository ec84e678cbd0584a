// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/RunSummary.h"

#include "core/control/FsmString.h"
#include "core/mission/MissionIdentity.h"

#include <QCoreApplication>
#include <QLocale>
#include <QStringList>

#include <optional>

namespace dtf::ui {

namespace {
QString tr(const char* text) {
    return QCoreApplication::translate("RunSummary", text);
}

QString text(const std::string& s) {
    return QString::fromStdString(s);
}
} // namespace

QString runSummary(const core::RunFolder& folder) {
    QString out = tr("Run %1\n").arg(text(folder.path()));
    std::optional<core::DesignSettings> settings;
    try {
        settings = folder.settings();
    } catch (const std::exception& e) {
        return out + tr("Settings: %1\n").arg(QString::fromUtf8(e.what()));
    }
    const QLocale locale;
    const core::DesignSettings& s = *settings;
    out += tr("Method: %1\n").arg(QString::fromUtf8(core::methodLabel(s.method).data()));
    try {
        const core::Mission m = folder.mission();
        out += tr("Mission: %1 (identity %2), %3\n")
                   .arg(text(m.name), text(core::missionIdentity(m)),
                        s.missionPath.empty() ? tr("from unsaved edits, not a file")
                                              : tr("from %1").arg(text(s.missionPath)));
    } catch (const std::exception& e) {
        out += tr("Mission: %1\n").arg(QString::fromUtf8(e.what()));
    }
    out += tr("Seed: %1\n").arg(s.seed);
    if (s.method != core::DesignMethod::Manual) {
        const int its = s.budget.iterations;
        out += (its == 1 ? tr("Budget: 1 apprenticeship iteration of %2 experiments")
                         : tr("Budget: %1 apprenticeship iterations of %2 experiments").arg(its))
                   .arg(locale.toString(s.budget.experimentsPerRace)) +
               (s.budget.raceIterations > 0 ? tr(" (races of %1 iterations)").arg(s.budget.raceIterations)
                                            : QString()) +
               (s.warmStart ? tr(", warm-started") : QString()) + "\n";
    } else {
        out += tr("Baseline machines: %1\n").arg(text(s.baselineFolder));
    }
    out += tr("Simulations per estimate: %1; fresh seeds for the score: %2\n")
               .arg(s.budget.estimationRuns)
               .arg(s.budget.scoreRuns);
    if (const std::string p = folder.program(); !p.empty()) {
        out += tr("Program: %1\n").arg(text(p));
    }
    if (!folder.finished()) {
        std::size_t iterations = 0;
        try {
            iterations = folder.iterations().size();
        } catch (const std::exception&) { // shown as none so far
        }
        return out + (iterations == 1
                          ? tr("Not finished: 1 iteration so far. Resume it to go on.\n")
                          : tr("Not finished: %1 iterations so far. Resume it to go on.\n").arg(iterations));
    }
    core::DesignResult r;
    try {
        r = folder.result();
    } catch (const std::exception& e) {
        return out + tr("Result: %1\n").arg(QString::fromUtf8(e.what()));
    }
    QStringList d, seeds;
    for (const double v : r.score.distances) {
        d << QString::number(v, 'f', 3);
    }
    for (const std::uint64_t seed : r.score.seeds) {
        seeds << QString::number(seed);
    }
    out += tr("Score on %1 fresh seeds: L2 %2 (d = %3)\n")
               .arg(r.score.runs)
               .arg(r.score.l2, 0, 'f', 4)
               .arg(d.join(QStringLiteral(", ")));
    out += tr("Score seeds (dtf evaluate --run gives the same L2 on them): %1\n").arg(seeds.join(' '));
    for (const core::KeptIteration& b : r.best) {
        out += tr("Loop %1 kept iteration %2: %3\n")
                   .arg(b.loop)
                   .arg(b.iteration)
                   .arg(text(core::formatFsmString(b.machine)));
    }
    try {
        if (const auto cost = folder.cost()) {
            out += tr("Cost: %1 race experiments, %2 simulations, %3 s of simulated time\n")
                       .arg(locale.toString(cost->experiments), locale.toString(cost->simulations),
                            locale.toString(cost->simulatedSeconds(), 'f', 0));
        }
        if (const auto t = folder.timing()) {
            out += tr("Time: %1 s of wall time, %2 s of CPU time, in %3 sitting(s)\n")
                       .arg(t->seconds, 0, 'f', 0)
                       .arg(t->cpuSeconds, 0, 'f', 0)
                       .arg(t->sittings);
        }
    } catch (const std::exception& e) {
        out += QString::fromUtf8(e.what()) + "\n";
    }
    return out;
}

} // namespace dtf::ui
