// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/DurationEstimate.h"

#include "base/Duration.h"
#include "core/design/DesignMethod.h"

#include <QCoreApplication>

#include <algorithm>
#include <thread>

namespace dtf::ui {

namespace {
int cores() {
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}
/// Threads that simulate at once: at most one per core.
double effectiveThreads(int threads) {
    return static_cast<double>(threads <= 0 ? cores() : std::min(threads, cores()));
}
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
} // namespace

long long DurationEstimate::budgetExperiments(const core::DesignSettings& s) {
    if (s.method == core::DesignMethod::Manual) {
        return 0;
    }
    return s.budget.experimentsPerLoop() * (core::designsPerSubMission(s.method) ? 2 : 1);
}

std::optional<DurationEstimate::Estimate> DurationEstimate::of(const core::DesignSettings& s,
                                                               int threads) const {
    const bool manual = s.method == core::DesignMethod::Manual;
    // The cost of one unit of work: an experiment of the budget, or for the baseline a score run.
    const auto unitCost = [manual](const Measured& m) {
        const double work = manual ? static_cast<double>(std::max(1, m.settings.budget.scoreRuns))
                                   : static_cast<double>(budgetExperiments(m.settings));
        // In thread-seconds: its CPU time where it measured it (a design of an experiment shares its pool's
        // threads with the others, so its wall time times the threads would count theirs too).
        const double threadSeconds = m.timing.cpuSeconds > 0.0
                                         ? m.timing.cpuSeconds
                                         : m.timing.seconds * effectiveThreads(m.timing.threads);
        return threadSeconds / work;
    };
    std::vector<const Measured*> same, similar;
    for (const Measured& m : designs_) {
        if (m.timing.seconds <= 0.0) {
            continue;
        }
        const bool mManual = m.settings.method == core::DesignMethod::Manual;
        if (mManual != manual || (!manual && budgetExperiments(m.settings) <= 0)) {
            continue;
        }
        (m.settings.method == s.method ? same : similar).push_back(&m);
    }
    std::vector<const Measured*>& use = same.empty() ? similar : same;
    if (use.empty()) {
        return std::nullopt;
    }
    // The latest first: the machine as it is now.
    std::sort(use.begin(), use.end(), [](const Measured* a, const Measured* b) { return a->date > b->date; });
    use.resize(std::min(use.size(), kRecent));
    std::vector<double> costs;
    for (const Measured* m : use) {
        costs.push_back(unitCost(*m));
    }
    const double work = manual ? static_cast<double>(std::max(1, s.budget.scoreRuns))
                               : static_cast<double>(budgetExperiments(s));
    return Estimate{median(costs) * work / effectiveThreads(threads), static_cast<int>(use.size()),
                    !same.empty()};
}

QString DurationEstimate::text(const core::DesignSettings& s, int threads) const {
    const auto e = of(s, threads);
    if (!e) {
        return QCoreApplication::translate("DurationEstimate", "no estimate yet");
    }
    const QString method = QString::fromUtf8(core::methodLabel(s.method).data());
    const auto tr = [](const char* t) { return QCoreApplication::translate("DurationEstimate", t); };
    QString of;
    if (e->sameMethod) {
        of = e->basedOn == 1 ? tr("1 recent %1 design here").arg(method)
                             : tr("%1 recent %2 designs here").arg(e->basedOn).arg(method);
    } else {
        of = e->basedOn == 1 ? tr("1 recent design of another method here")
                             : tr("%1 recent designs of other methods here").arg(e->basedOn);
    }
    return QCoreApplication::translate("DurationEstimate", "expected ≈ %1 (from %2)")
        .arg(QString::fromStdString(base::formatDuration(e->seconds)), of);
}

} // namespace dtf::ui
