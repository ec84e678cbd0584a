// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/RunSummary.h"

#include <QCoreApplication>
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
        text += tr("Settings: %1\n").arg(QString::fromStdString(settings.dump()));
    }
    if (!result.is_object() || !result.contains("score")) {
        return text + tr("Not finished: %1 iterations so far. Resume it to go on.\n").arg(iterations);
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
