// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/RandomGenerator.h"
#include "core/tuning/TuningSpace.h"

#include <cstddef>
#include <vector>

namespace dtf::core {

/// How irace samples configurations (docs/iterated-frace.md, "Sampling model"): uniformly in the first
/// iteration, then around an elite from the elite's model: per categorical parameter a probability for
/// each value, per numeric or ordinal one the spread of a truncated normal around the elite's value.
struct SamplingModel {
    std::vector<std::vector<double>> probabilities; ///< categorical: per value
    std::vector<double> sigma;                      ///< numeric and ordinal
    std::vector<double> sigmaInitial;

    /// The model an elite gets after the first race: uniform probabilities, spreads of half the range (0.5
    /// of a log-scaled or dependent range, which the spread is then a fraction of).
    static SamplingModel initial(const TuningSpace& space);

    /// A categorical parameter's probabilities after an elite with value `chosen` goes into iteration j of
    /// `iterations` (elitist irace caps them at 0.2^(1/d) and normalises again).
    static void updateProbabilities(std::vector<double>& p, std::size_t chosen, int iteration, int iterations,
                                    int freeParameters, bool elitist);
    /// A numeric spread after `newCount` configurations are about to be sampled: sigma (1 / N_new)^(1/d).
    static double shrunkSigma(double sigma, int newCount, int freeParameters);
    /// Soft restart: the probabilities flattened towards their largest and the spreads widened, when the
    /// elite's samples came out alike.
    void widen(int newCount, int freeParameters);

    /// A configuration around `parent`, parameter by parameter in the space's order.
    Configuration sampleAround(const TuningSpace& space, const Configuration& parent,
                               base::RandomGenerator& rng, int digits) const;
};

/// A configuration drawn uniformly, parameter by parameter in the space's order (irace's first iteration):
/// categorical and ordinal values uniform, integers floor(U[lo, hi + 1)), reals U[lo, hi] rounded to
/// `digits`, log-scaled ones uniform in log space. Also how DTF Studio draws a random machine.
Configuration sampleUniform(const TuningSpace& space, base::RandomGenerator& rng, int digits);

/// Whether two configurations are alike in irace's soft-restart sense: the same categorical values and
/// numbers within `threshold` of their range (irace's softRestartThreshold, 10^-digits by default).
bool similarConfigurations(const TuningSpace& space, const Configuration& a, const Configuration& b,
                           double threshold);

/// R's round(x, digits) (half to even at the last digit, as R's IEC 60559 rounding).
double roundTo(double x, int digits);

} // namespace dtf::core
