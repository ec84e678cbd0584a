// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/JsonFile.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace dtf::core {

/// How much work one design gets: its apprenticeship-learning iterations, each one Iterated F-race of
/// `experimentsPerRace` experiments, the simulations that estimate mu of each iteration's controller, and
/// the fresh-seed simulations that score the result.
struct DesignBudget {
    int iterations = 15;
    long long experimentsPerRace = 100'000;
    int raceIterations = 0; ///< irace's nbIterations; 0: irace's default for the space
    int estimationRuns = 10;
    int scoreRuns = 10;

    /// The paper's: 15 iterations of races of 100,000 experiments, mu and scores on 10 runs each.
    static DesignBudget paper();
    /// The same shape, small enough for a whole protocol in a few hours on a 2-core machine.
    static DesignBudget quick();
    /// A few seconds per design: to see that everything works.
    static DesignBudget smoke();
    /// "paper", "quick" or "smoke"; nothing for another name.
    static std::optional<DesignBudget> named(const std::string& name);
    static const std::vector<std::string>& names();

    /// Experiments of all races of one apprenticeship loop.
    long long experimentsPerLoop() const { return static_cast<long long>(iterations) * experimentsPerRace; }

    /// Its fields into a settings object ("iterations", "budget", "raceIterations", "estimationRuns",
    /// "scoreRuns"), and back.
    void writeTo(nlohmann::json& j) const;
    static DesignBudget readFrom(const base::JsonField& f);

    bool operator==(const DesignBudget&) const = default;
};

} // namespace dtf::core
