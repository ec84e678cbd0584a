// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DesignResult.h"
#include "ui/plots/Figure.h"
#include "ui/runs/SeedScores.h"

namespace dtf::ui {

/// A controller's scores on many seeds as a strip plot: for d of each sub-mission and for L2, one point per
/// seed's run (spread sideways so that equal values stay apart), a bar at the mean of the seeds with their
/// quartiles, the score of the mean features over every seed (what `dtf evaluate` prints) as a line, and
/// the design's own fresh-seed score as a diamond beside it.
class SeedStripPlot : public Figure {
    Q_OBJECT
public:
    explicit SeedStripPlot(QWidget* parent = nullptr);
    /// Shows the scores; `own` is the design's recorded score (its d and L2), drawn beside them.
    void setScores(const SeedScores& scores, const core::DesignScore& own);
    void clear();
    /// The points drawn per measure (d1, d2, L2), for tests.
    int pointCount(int measure) const;
    QString csv() const override;

private:
    std::vector<QCPGraph*> strips_;
    QString csv_;
};

} // namespace dtf::ui
