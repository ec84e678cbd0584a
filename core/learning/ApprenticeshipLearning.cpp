// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/learning/ApprenticeshipLearning.h"

#include "core/features/FeatureMap.h"

#include <cmath>
#include <stdexcept>

namespace dtf::core {

ApprenticeshipLearning::ApprenticeshipLearning(std::vector<std::vector<double>> expert, Estimator estimate,
                                               Designer design)
    : expert_(std::move(expert)), estimate_(std::move(estimate)), design_(std::move(design)) {
    if (expert_.empty()) {
        throw std::invalid_argument("apprenticeship learning: no sub-mission");
    }
}

LearningIteration ApprenticeshipLearning::measure(int iteration, sim::StateMachine machine) {
    LearningIteration it;
    it.iteration = iteration;
    it.machine = std::move(machine);
    it.mu = estimate_(it.machine);
    if (it.mu.size() != expert_.size()) {
        throw std::logic_error("apprenticeship learning: the estimator gave " + std::to_string(it.mu.size()) +
                               " feature vectors for " + std::to_string(expert_.size()) + " sub-missions");
    }
    double sum = 0.0;
    for (std::size_t k = 0; k < expert_.size(); ++k) {
        it.distances.push_back(featureDistance(it.mu[k], expert_[k]));
        sum += it.distances.back() * it.distances.back();
    }
    it.l2 = std::sqrt(sum);
    return it;
}

std::vector<LearningIteration>
ApprenticeshipLearning::run(const sim::StateMachine& initial, int iterations,
                            const std::function<void(const LearningIteration&)>& onIteration) {
    std::vector<LearningIteration> history;
    history.push_back(measure(0, initial));
    if (onIteration) {
        onIteration(history.back());
    }
    for (int i = 1; i <= iterations; ++i) {
        // One SVM per sub-mission, against every policy so far.
        std::vector<std::vector<double>> weights;
        std::vector<double> margins;
        for (std::size_t k = 0; k < expert_.size(); ++k) {
            std::vector<std::vector<double>> policies;
            for (const LearningIteration& h : history) {
                policies.push_back(h.mu[k]);
            }
            const MaxMarginResult r = maxMarginStep(expert_[k], policies);
            weights.push_back(r.weights);
            margins.push_back(r.margin);
        }
        LearningIteration it = measure(i, design_(weights, i));
        it.weights = std::move(weights);
        it.margins = std::move(margins);
        history.push_back(std::move(it));
        if (onIteration) {
            onIteration(history.back());
        }
    }
    return history;
}

const LearningIteration& ApprenticeshipLearning::best(const std::vector<LearningIteration>& history) {
    if (history.empty()) {
        throw std::invalid_argument("apprenticeship learning: no iterations");
    }
    const LearningIteration* b = &history.front();
    for (const LearningIteration& h : history) {
        if (h.l2 < b->l2) {
            b = &h;
        }
    }
    return *b;
}

} // namespace dtf::core
