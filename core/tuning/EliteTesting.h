// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/IteratedRace.h"

#include <cstdint>
#include <string>
#include <vector>

namespace dtf::core {

/// irace's testing phase: after the tuning, elite configurations run once on every test instance (irace's
/// testInstancesDir / testInstancesFile), each instance with one seed that all configurations share. The
/// runs are outside the budget.
struct EliteTest {
    std::vector<int> configurations;        ///< the ids tested (the columns)
    std::vector<std::string> instanceIds;   ///< "1t", "2t", ... (the rows), as irace names test instances
    std::vector<std::uint64_t> seeds;       ///< per test instance
    std::vector<std::vector<double>> costs; ///< [instance][configuration]
};

/// Which configurations irace tests: the first `testNbElites` final elites, or with `testIterationElites`
/// the first `testNbElites` elites of every iteration, in iteration order, each id once.
std::vector<int> elitesToTest(const TuningResult& result, int testNbElites, bool testIterationElites);

/// Runs `ids` (of `result`) on `instanceCount` test instances with Scenario::parallel threads; the seeds
/// come from their own stream of `seed`, so the test is the same whatever the number of threads.
/// `target`'s instance argument is the test instance's index.
EliteTest testElites(const std::vector<int>& ids, const TuningResult& result, int instanceCount,
                     std::uint64_t seed, int threads, const TargetFunction& target);

} // namespace dtf::core
