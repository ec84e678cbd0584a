// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/Simulation.h"

#include <nlohmann/json.hpp>

#include <string>

namespace dtf::core {

/// What a finished simulation reports to a person or a script: its settings and the robots' poses at
/// each capture and at the end.
struct SimulationSummary {
    std::uint64_t seed = 0;
    int robotCount = 0;
    int steps = 0;
    double wallSeconds = 0.0;
    std::vector<sim::Capture> captures; ///< the captures of the run, then the final poses

    static SimulationSummary of(const sim::Simulation& simulation, double wallSeconds);

    /// A table for the terminal: one line per robot with x, y (m) and heading (rad) at the end.
    std::string text() const;
    nlohmann::json json() const;
};

} // namespace dtf::core
