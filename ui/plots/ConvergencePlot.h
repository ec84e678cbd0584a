// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/experiment/ResultsTable.h"
#include "ui/plots/Figure.h"

namespace dtf::ui {

/// How a design converges: per apprenticeship iteration, the margin t and the distance d of each
/// sub-mission and the L2 of the controller it designed (DTF-2SO's two loops one after the other). The run
/// panel feeds it live, one iteration at a time.
class ConvergencePlot : public Figure {
    Q_OBJECT
public:
    explicit ConvergencePlot(QWidget* parent = nullptr);
    /// Starts over, titled for this design.
    void reset(const QString& title);
    void addIteration(const core::IterationRecord& it);
    void setIterations(const std::vector<core::IterationRecord>& its);
    int iterationCount() const { return static_cast<int>(iterations_.size()); }
    /// Whether iteration `iteration` of loop `loop` is drawn.
    bool hasIteration(int loop, int iteration) const;
    QString csv() const override;

private:
    void rescale();
    std::vector<core::IterationRecord> iterations_;
    QCPGraph *l2_, *d1_, *d2_, *t1_, *t2_;
    QCPItemText* placeholder_ = nullptr; ///< shown while there is no iteration
public:
    /// Whether the plot shows its "no iteration yet" line (and no ticks) instead of data.
    bool showsPlaceholder() const { return placeholder_ != nullptr && placeholder_->visible(); }
};

} // namespace dtf::ui
