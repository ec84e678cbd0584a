// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/experiment/ResultsTable.h"

#include <string>

namespace dtf::core {

/// The tables of an experiment's results, as `dtf experiment` prints them: the median fresh-seed L2 of
/// each mission and method with the paired test of the lowest against the runner-up, how often one
/// method's median is below another's, and what each method's designs cost. The comparisons follow from
/// the methods present: every racing method against the manual baseline, and every racing method against
/// each one listed before it.
class ExperimentReport {
public:
    explicit ExperimentReport(const ResultsTable& results) : results_(results) {}

    std::string medianTable() const;
    /// The median per design of the experiments and the simulated seconds, part by part, and the sums;
    /// designs without a cost record are left out and counted.
    std::string costTable() const;

private:
    const ResultsTable& results_;
};

} // namespace dtf::core
