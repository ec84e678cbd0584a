// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/RaceBudget.h"

#include <algorithm>
#include <cmath>

namespace dtf::core {

RaceBudget::RaceBudget(const Scenario& scenario, int freeParameters)
    : scenario_(scenario), freeParameters_(std::max(1, freeParameters)),
      iterations_(scenario.nbIterations > 0 ? scenario.nbIterations : defaultIterations(freeParameters_)),
      minimumSurvivors_(scenario.minNbSurvival > 0 ? scenario.minNbSurvival
                                                   : defaultIterations(freeParameters_)),
      muPrime_(std::max(scenario.mu, scenario.firstTest)) {
}

int RaceBudget::defaultIterations(int d) {
    return static_cast<int>(std::floor(2.0 + std::log2(static_cast<double>(std::max(1, d)))));
}

long long RaceBudget::minimum() const {
    const long long nMin = minimumSurvivors_, nIter = iterations_;
    const long long te = scenario_.eachTest, tn = scenario_.elitistNewInstances, mu = muPrime_;
    if (!scenario_.elitist) {
        return (nMin + 1) * nIter * (mu + 5 * te);
    }
    if (nIter <= 5) {
        return (nMin + 1) * nIter * (mu + te + (nIter - 1) * std::max(te, tn));
    }
    return (nMin + 1) * nIter * (mu + te + (nIter - 5) * tn + 5 * std::max(te, tn));
}

int RaceBudget::configurationsFor(int j, long long budget, int entriesSeen, int elites) const {
    const long long te = scenario_.eachTest, tn = scenario_.elitistNewInstances;
    const long long base = muPrime_ + te * std::min(5, j);
    if (j == 1 || !scenario_.elitist) {
        return static_cast<int>(std::min<long long>(1024, budget / base));
    }
    const long long cover = (entriesSeen + tn + te - 1) / te * te;
    return static_cast<int>(std::min<long long>(
        1024, (budget + static_cast<long long>(elites) * entriesSeen) / std::max(base, cover)));
}

} // namespace dtf::core
