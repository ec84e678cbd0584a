// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/RunSummary.h"

#include "core/design/DesignMethod.h"

#include <QCoreApplication>
#include <QLocale>
#include <QStringList>

#include <vector>

namespace dtf::ui {

namespace {
QString tr(const char* text) {
    return QCoreApplication::translate("RunSummary", text);
}
} // namespace

QString runSummary(const QString& folder, const nlohmann::json& settings, const nlohmann::json& result,
                   std::size_t iterations) {
    QString text = tr("Run %1\n").arg(folder);
    if (settings.is_object()) {
        // The settings as a list a person reads, not the file's JSON.
        const auto method = core::methodFromKey(settings.value("method", std::string()));
        const QString label = method ? QString::fromUtf8(core::methodLabel(*method).data())
                                     : QString::fromStdString(settings.value("method", std::string("?")));
        const QLocale locale;
        text += tr("Method: %1\n").arg(label);
        text +=
            tr("Mission file: %1\n").arg(QString::fromStdString(settings.value("mission", std::string())));
        text += tr("Seed: %1\n").arg(settings.value("seed", 0LL));
        if (method != core::DesignMethod::Manual) {
            const int its = settings.value("iterations", 0);
            const int raceIts = settings.value("raceIterations", 0);
            text += (its == 1 ? tr("Budget: 1 apprenticeship iteration of %2 experiments")
                              : tr("Budget: %1 apprenticeship iterations of %2 experiments").arg(its))
                        .arg(locale.toString(settings.value("budget", 0LL))) +
                    (raceIts > 0 ? tr(" (races of %1 iterations)").arg(raceIts) : QString()) +
                    (settings.value("warmStart", false) ? tr(", warm-started") : QString()) + "\n";
        } else {
            text += tr("Baseline machines: %1\n")
                        .arg(QString::fromStdString(settings.value("baselineFolder", std::string())));
        }
        text += tr("Simulations per estimate: %1; fresh seeds for the score: %2\n")
                    .arg(settings.value("estimationRuns", 0))
                    .arg(settings.value("scoreRuns", 0));
    }
    if (!result.is_object() || !result.contains("score")) {
        return text + (iterations == 1
                           ? tr("Not finished: 1 iteration so far. Resume it to go on.\n")
                           : tr("Not finished: %1 iterations so far. Resume it to go on.\n").arg(iterations));
    }
    const nlohmann::json& score = result["score"];
    QStringList d;
    for (const double v : score.value("distances", std::vector<double>{})) {
        d << QString::number(v, 'f', 3);
    }
    text += tr("Score on %1 fresh seeds: L2 %2 (d = %3)\n")
                .arg(score.value("runs", 0))
                .arg(score.value("l2", 0.0), 0, 'f', 3)
                .arg(d.join(QStringLiteral(", ")));
    for (const auto& b : result.value("best", nlohmann::json::array())) {
        text += tr("Loop %1 kept iteration %2: %3\n")
                    .arg(b.value("loop", 1))
                    .arg(b.value("iteration", 0))
                    .arg(QString::fromStdString(b.value("controller", "")));
    }
    return text;
}

} // namespace dtf::ui
