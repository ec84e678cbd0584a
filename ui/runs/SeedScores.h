// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/evaluation/Evaluation.h"
#include "core/experiment/ResultsTable.h"

#include <string>
#include <vector>

namespace dtf::ui {

/// A controller's score on many seeds, as `dtf evaluate` gives it (d per sub-mission and L2 of the runs'
/// mean features: core::Evaluation), and the same measures of each seed's run on its own, with their
/// spread: what the run panel's evaluation shows.
struct SeedScores {
    /// One measure (d of a sub-mission, or L2) of every seed's run, with its spread.
    struct Measure {
        std::string name;          ///< "d1 (A)", "L2"
        double pooled = 0.0;       ///< of the mean features over every run (dtf evaluate's number)
        std::vector<double> seeds; ///< of each run on its own, in seed order
        double mean = 0.0, sd = 0.0;
        core::BoxStatistics box; ///< quartiles of the per-seed values
    };
    core::Evaluation evaluation;
    std::vector<Measure> measures; ///< d of each sub-mission, then L2

    static SeedScores of(core::Evaluation e);
};

} // namespace dtf::ui
