// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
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
    double pseudoMedian = 0.0; ///< Hodges-Lehmann estimate of the median of x - y (the shift of x from y)
    bool exact = false;        ///< exact distribution (no ties, no zeros, fewer than 50 pairs)
    /// The confidence interval of the shift, from the Walsh averages of the differences as R's
    /// wilcox.test(conf.int = TRUE) takes it: the order statistics the signed-rank distribution gives for
    /// the confidence asked (with ties or zeros, from its normal approximation).
    double shiftLow = 0.0;
    double shiftHigh = 0.0;
    double confidence = 0.0; ///< the confidence that interval achieves (at least the one asked, when exact)
};

/// The paired Wilcoxon signed-rank test of x against y, as R's wilcox.test(x, y, paired = TRUE,
/// conf.int = TRUE, conf.level = confidence).
WilcoxonResult wilcoxonPaired(std::span<const double> x, std::span<const double> y, double confidence = 0.95);

/// The signed-rank test stratified over samples of paired differences (x - y), for a shift of one
/// direction over strata of different scales (missions, say): each stratum's differences are ranked on
/// their own, and the sum of the strata's V is compared with the sum of their null means and variances
/// (normal approximation, each stratum's tie correction, R's continuity correction). A stratum of large
/// differences weighs no more than one of small ones, as it would if all were ranked together.
struct StratifiedSignedRankResult {
    double statistic = 0.0; ///< the sum of the strata's V
    double expected = 0.0;  ///< its mean under no shift
    std::size_t pairs = 0;
    double pValue = 1.0; ///< two-sided
};
StratifiedSignedRankResult signedRankStratified(std::span<const std::vector<double>> differences);

/// Holm's step-down adjustment of p-values for testing them all at once, as R's p.adjust(p, "holm"): the
/// i-th smallest of m is multiplied by m - i + 1, and no adjusted p is below one of a smaller p. A result
/// is significant at level alpha across the family when its adjusted p is below alpha.
std::vector<double> holmAdjusted(std::span<const double> p);

} // namespace dtf::core
