// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/experiment/ResultsTable.h"
#include "ui/plots/Figure.h"

namespace dtf::ui {

class NotchedBoxPlot;

/// Fig. 3 of the paper: notched box-plots of the fresh-seed L2 of each design, per mission and method
/// (lower is better).
class L2BoxPlot : public Figure {
    Q_OBJECT
public:
    explicit L2BoxPlot(const core::ResultsTable& results, QWidget* parent = nullptr);
    QString csv() const override;
    /// The boxes of a variant, or of a method's first variant.
    NotchedBoxPlot* boxes(const core::DesignVariant& v) const;
    NotchedBoxPlot* boxes(core::DesignMethod m) const;
    /// What the figure says under its axes when a notch reaches past its box's hinges (too few designs for
    /// the notch to mean much); empty when none does.
    QString notchWarning() const { return notchWarning_; }

private:
    QString notchWarning_;
    std::vector<std::pair<core::DesignVariant, NotchedBoxPlot*>> boxes_;
    QString csv_;
};

} // namespace dtf::ui
