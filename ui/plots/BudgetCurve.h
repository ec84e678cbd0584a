// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/experiment/ResultsTable.h"
#include "ui/plots/Figure.h"

namespace dtf::ui {

/// How a method's designs of one mission improve with budget: the median fresh-seed L2 against the
/// experiments per race (a log axis), a line per method (warm-started apart), the quartiles as a bar at
/// each budget. Drawn for a mission whose designs are of more than one race budget.
class BudgetCurve : public Figure {
    Q_OBJECT
public:
    BudgetCurve(const core::ResultsTable& results, const std::string& mission, QWidget* parent = nullptr);
    QString csv() const override;
    /// Whether a mission's racing designs are of more than one race budget.
    static bool applies(const core::ResultsTable& results, const std::string& mission);

private:
    QString csv_;
};

} // namespace dtf::ui
