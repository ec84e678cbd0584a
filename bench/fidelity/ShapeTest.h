// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <vector>

namespace dtf::bench {

/// The values one simulator gave on one start: each inner vector one run (every robot's nearest-neighbour
/// distance, say, or a run's single centroid displacement).
struct Stratum {
    std::vector<std::vector<double>> reference; // ARGoS's runs of this start (one in the reference file)
    std::vector<std::vector<double>> ours;      // our runs of the same start, one per seed
};

struct ShapeTestResult {
    double distance = 0.0; // the two-sample Kolmogorov-Smirnov distance of the pooled values
    double p = 1.0;        // its permutation p-value
    int permutations = 0;
};

/// The largest gap between the empirical distribution functions of a and b (Smirnov's two-sample
/// statistic D; ties are stepped over together, so equal samples give 0).
double kolmogorovSmirnovDistance(std::vector<double> a, std::vector<double> b);

/// Do the reference's values and ours come from one distribution? The statistic is the Kolmogorov-
/// Smirnov distance between all the reference's values and all of ours. Its textbook p-value assumes
/// independent values, but the 20 robots of one run are not independent (in a cluster they move together),
/// so it would reject far too often; and our runs of one start share that start. So the p-value is a
/// stratified permutation test's instead: if both simulators behave alike, then on each start the
/// reference's run is as likely to be any of that start's runs, so relabelling, start by start, which whole
/// runs are the reference's gives D's distribution under the null (Good, "Permutation, Parametric and
/// Bootstrap Tests of Hypotheses", 3rd ed., Springer 2005, ch. 3 and 6). p = (1 + #{D* >= D}) / (1 + B).
ShapeTestResult stratifiedShapeTest(const std::vector<Stratum>& strata, int permutations, std::uint64_t seed);

/// The q-quantile of v (R's default, type 7: linear between order statistics).
double quantile(std::vector<double> v, double q);

} // namespace dtf::bench
