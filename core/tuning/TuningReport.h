// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/EliteTesting.h"
#include "core/tuning/IteratedRace.h"
#include "core/tuning/TuningSpace.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

namespace dtf::core {

/// What `dtf tune` reports at the end of a run: the final elites and the testing phase, printed as irace
/// prints them, or as JSON.
struct TuningReport {
    const TuningSpace& space;
    const TuningResult& result;
    int digits = 4;              ///< the scenario's
    double seconds = 0.0;        ///< wall time of the tuning, without the testing phase
    double cpuSecondsSelf = 0.0; ///< the tuner's own CPU time, without the target runs (child processes)
    std::string log;             ///< the experiment log
    int testNbElites = 1;        ///< irace's testNbElites and testIterationElites, as the scenario sets them
    bool testIterationElites = false;
    bool hasTestInstances = false;
    EliteTest test = {}; ///< the testing phase; no configurations: it did not run

    /// As irace prints its final elites (a table of their values, then their command lines, best first),
    /// then its testing phase, whose headings it prints whether or not there are test instances. The
    /// notes are stamped now.
    void print(std::ostream& out) const;
    /// experiments, iterations, seconds, cpuSecondsSelf, log, the elites (id, values, commandLine) and,
    /// when the testing phase ran, testing (configurations, instances, seeds,
    /// costs[instance][configuration]).
    nlohmann::json json() const;
};

} // namespace dtf::core
