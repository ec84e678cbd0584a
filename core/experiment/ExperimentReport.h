// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/experiment/ResultsTable.h"
#include "core/tuning/Statistics.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace dtf::core {

/// The tables of an experiment's results, as `dtf experiment` prints them, a column per variant
/// (method, warm start, budget; ResultsTable): the median fresh-seed L2 of each mission with the paired
/// test of the lowest against the runner-up, Holm-adjusted over the missions; how often one method's median
/// is below another's; the recommended method (recommendedMethod()) against every other, mission by
/// mission, with the Hodges-Lehmann shift, its 95 % interval, p and Holm-adjusted p, and every pair of the
/// missions pooled in one test; and what each method's designs cost. The comparisons follow from the
/// methods present: every racing method against the manual baseline, and every racing method against each
/// one listed before it.
class ExperimentReport {
public:
    explicit ExperimentReport(const ResultsTable& results);

    std::string medianTable() const;
    /// The median per design of the experiments and the simulated seconds, part by part, and the sums;
    /// designs without a cost record are left out and counted.
    std::string costTable() const;
    /// The recommended method's variant in the table (of its most-run budget), if it has one.
    std::optional<DesignVariant> ours() const;
    /// The median table and the recommended method's comparisons as Markdown tables, for a paper or a
    /// README: a cell per comparison and mission gives the shift, its interval and the Holm-adjusted p (in
    /// bold below 0.05); a row gives the missions' stratified test, rows the counts of lower and higher
    /// medians.
    std::string markdown() const;

private:
    using ByDesign = std::map<int, double>;
    /// The recommended method against one other variant, over the missions both have.
    struct Comparison {
        struct Row {
            std::string mission;
            std::size_t pairs = 0;
            WilcoxonResult w;
            double holm = 1.0;               ///< p adjusted over the comparison's missions
            double mine = 0.0, theirs = 0.0; ///< the medians
        };
        DesignVariant other;
        std::vector<Row> rows;
        /// The missions' pairs in one test, stratified by mission (two missions or more).
        std::optional<StratifiedSignedRankResult> pooled;
        std::size_t pooledBelow = 0; ///< of its pairs, those where the recommended method is lower
        /// The missions where the difference is significant and the recommended method lower (or higher).
        std::vector<std::string> significantly(bool lower) const;
        /// On how many missions the recommended method's median is lower (or higher).
        std::size_t missionsWithMedian(bool lower) const;
    };
    const ByDesign* of(const std::string& mission, const DesignVariant& v) const;
    /// The recommended method against every other variant present, as comparisons() prints them.
    std::vector<Comparison> comparisonsOfOurs() const;
    /// The recommended method against every other, mission by mission.
    std::string comparisons() const;

    const ResultsTable& results_;
    std::map<std::string, std::map<DesignVariant, ByDesign>> l2_; ///< mission -> variant -> L2 by design
};

} // namespace dtf::core
