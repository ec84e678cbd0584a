// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/JsonFile.h"
#include "sim/control/StateMachine.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

namespace dtf::core {

/// One apprenticeship iteration of a design as the tables and figures see it: a line of its run folder's
/// learning record (which also holds mu and the machine), or an entry of an experiment's results.
struct IterationRecord {
    int loop = 1;
    int iteration = 0;                        ///< 0: the random initial machine
    std::vector<std::vector<double>> weights; ///< one w per sub-mission of the loop; empty for iteration 0
    std::vector<double> margins;              ///< t per sub-mission of the loop
    std::vector<double> distances;            ///< d per sub-mission of the loop
    double l2 = 0.0;
    /// The run folder's record only: mu per sub-mission of the loop, and the machine.
    std::vector<std::vector<double>> mu;
    std::optional<sim::StateMachine> machine;

    /// Reads the fields above (mu and the machine when present; others are ignored); a wrong or missing one
    /// fails naming it.
    static IterationRecord fromJson(const base::JsonField& j);
    /// The fields above but mu and the machine: an experiment's results list no more.
    nlohmann::json json() const;
};

} // namespace dtf::core
