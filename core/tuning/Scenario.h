// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

namespace dtf::core {

/// The options of Iterated F-race, with irace's names and defaults (docs/iterated-frace.md, "Options and
/// defaults").
struct Scenario {
    long long maxExperiments = 0; ///< the budget B, in target runs
    int digits = 4;               ///< decimals of real parameters
    int firstTest = 5;            ///< entries before the first elimination test
    int eachTest = 1;             ///< entries between tests
    bool elitist = true;
    int elitistNewInstances = 1;
    int elitistLimit = 2;  ///< stop a race after this many tests without elimination (0: never)
    int minNbSurvival = 0; ///< 0: floor(2 + log2 d)
    int nbIterations = 0;  ///< 0: floor(2 + log2 d), a minimum
    int mu = 5;
    int nbConfigurations = 0;                ///< configurations per race (0: from the budget)
    long long nbExperimentsPerIteration = 0; ///< budget per iteration (0: from the budget)
    double softRestartThreshold = -1.0;      ///< below 0: 10^-digits, irace's default
    double confidence = 0.95;
    bool softRestart = true;
    bool deterministic = false;  ///< each instance at most once
    bool sampleInstances = true; ///< shuffle the instance order
    std::uint64_t seed = 1;
    int parallel = 1; ///< target runs at a time (threads)
};

} // namespace dtf::core
