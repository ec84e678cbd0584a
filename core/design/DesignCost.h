// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace dtf::core {

/// What a finished design spent, so that methods are compared at a known cost: the experiments its races
/// ran, and the robot time it simulated, part by part. The design counts it as it runs and keeps it beside
/// its result (cost.json), so it outlives the race logs.
///
/// Counted as a run from start to end needs them: a resumed run that replays finished races from their
/// logs counts their experiments as run. A lead-in (DTF-2SO-seq's second loop) is simulated once per seed
/// the loop asks for, races and estimates together; a rank race simulates each pair of twin instances once.
struct DesignCost {
    long long experiments = 0;    ///< race experiments: the budget the design spent
    long long simulations = 0;    ///< simulations of every kind below
    double raceSeconds = 0.0;     ///< simulated for the races
    double estimateSeconds = 0.0; ///< for apprenticeship learning's estimates of each iteration's machine
    double scoreSeconds = 0.0;    ///< for the final score on fresh seeds
    double leadInSeconds = 0.0;   ///< for lead-ins (where the first machine leaves the swarm)

    double simulatedSeconds() const { return raceSeconds + estimateSeconds + scoreSeconds + leadInSeconds; }
    /// Adds `runs` simulations of `seconds` each to the part `part` (one of the members above).
    void simulate(long long runs, double seconds, double DesignCost::*part);

    nlohmann::json json() const;
    /// `file` names the file in messages; throws RunFolderError.
    static DesignCost fromJson(const nlohmann::json& j, const std::string& file);
};

} // namespace dtf::core
