// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace dtf::core {

/// What a finished design spent, read back from its run folder, so that methods are compared at a known
/// cost: the experiments its races ran, and the robot time it simulated, part by part.
///
/// Counted as a run from start to end needs them (a resumed run replays its logs and does not simulate
/// those experiments again). A lead-in (DTF-2SO-seq's second loop) is simulated once per seed the loop
/// asks for, races and estimates together; a rank race simulates each pair of twin instances once.
struct DesignCost {
    static constexpr const char* kFileName = "cost.json"; ///< in a run folder, beside result.json

    long long experiments = 0;    ///< race experiments: the budget the design spent
    long long simulations = 0;    ///< simulations of every kind below
    double raceSeconds = 0.0;     ///< simulated for the races
    double estimateSeconds = 0.0; ///< for apprenticeship learning's estimates of each iteration's machine
    double scoreSeconds = 0.0;    ///< for the final score on fresh seeds
    double leadInSeconds = 0.0;   ///< for lead-ins (where the first machine leaves the swarm)

    double simulatedSeconds() const { return raceSeconds + estimateSeconds + scoreSeconds + leadInSeconds; }

    /// What `folder`'s finished design spent: its cost.json, which a design writes as it finishes, or,
    /// in a folder from before there was one, counted from its race logs. So a folder keeps its cost once
    /// its bulky race logs are gone (an archived experiment). Throws RunFolderError when `folder` holds no
    /// finished design, and the readers' errors when one of its files is broken.
    static DesignCost of(const std::string& folder);

    /// Counted from the run folder's race logs, learning record, settings and mission, whether or not the
    /// design has finished; what a design writes into cost.json.
    static DesignCost count(const std::string& folder);

    /// Counts (count()) and writes it into `folder`'s cost.json, atomically.
    static void record(const std::string& folder);

    nlohmann::json json() const;
    static DesignCost fromJson(const nlohmann::json& j, const std::string& file);
};

} // namespace dtf::core
