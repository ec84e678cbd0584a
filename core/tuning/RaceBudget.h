// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/Scenario.h"

namespace dtf::core {

/// irace 3.5's arithmetic of the budget (docs/iterated-frace.md, "Budget and iterations" and
/// "Configurations per iteration"), for a scenario on a space of `freeParameters` (d) parameters that are
/// not fixed.
class RaceBudget {
public:
    RaceBudget(const Scenario& scenario, int freeParameters);

    /// N^iter = N^min = floor(2 + log2 d), irace's default number of iterations and of survivors.
    static int defaultIterations(int freeParameters);

    int freeParameters() const { return freeParameters_; }
    /// The iterations asked for (a minimum: more follow while the budget lasts), and N^min.
    int iterations() const { return iterations_; }
    int minimumSurvivors() const { return minimumSurvivors_; }
    /// mu' = max(mu, firstTest).
    int muPrime() const { return muPrime_; }
    /// The least budget irace accepts for the scenario.
    long long minimum() const;
    /// N_j, the configurations of iteration j given its budget B_j, the entries seen so far (T_old) and the
    /// elites carried into it.
    int configurationsFor(int iteration, long long budget, int entriesSeen, int elites) const;

private:
    Scenario scenario_;
    int freeParameters_;
    int iterations_;
    int minimumSurvivors_;
    int muPrime_;
};

} // namespace dtf::core
