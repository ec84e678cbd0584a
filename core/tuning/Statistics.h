// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <span>
#include <vector>

namespace dtf::core {

/// The statistics of irace's races (docs/iterated-frace.md, "Statistical tests"): the Friedman test with
/// Conover's post-hoc comparison for more than two configurations, the paired Wilcoxon signed-rank test for
/// two.
///
/// A block design is n rows (instances) by k columns (configurations), costs to minimise, row-major.
struct BlockDesign {
    int rows = 0;
    int columns = 0;
    std::vector<double> costs; ///< rows x columns
    double at(int row, int column) const { return costs[static_cast<std::size_t>(row * columns + column)]; }
};

/// Ranks 1..n of the values (ties share their average rank).
std::vector<double> ranks(std::span<const double> values);

struct FriedmanResult {
    double statistic = 0.0;       ///< T
    double pValue = 1.0;          ///< P(chi^2_{k-1} > T); NaN when undefined (every row all ties)
    std::vector<double> rankSums; ///< R_j
    /// Conover's critical difference of rank sums at the given confidence (0 when not computed).
    double criticalDifference = 0.0;
    /// The columns to keep: every one whose rank sum is within the critical difference of the best's,
    /// when the test rejects; all of them otherwise.
    std::vector<int> survivors;
};

/// The Friedman test at the given confidence (irace: 0.95) and, when it rejects, Conover's post-hoc
/// comparison against the best column.
FriedmanResult friedman(const BlockDesign& d, double confidence = 0.95);

struct WilcoxonResult {
    double statistic = 0.0;    ///< V: sum of the ranks of the positive differences x - y
    double pValue = 1.0;       ///< two-sided
    double pseudoMedian = 0.0; ///< Hodges-Lehmann estimate of the median of x - y
    bool exact = false;        ///< exact distribution (no ties, no zeros, fewer than 50 pairs)
};

/// The paired Wilcoxon signed-rank test of x against y, as R's wilcox.test(x, y, paired = TRUE).
WilcoxonResult wilcoxonPaired(std::span<const double> x, std::span<const double> y);

} // namespace dtf::core
