// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/learning/MaxMarginStep.h"
#include "sim/control/StateMachine.h"

#include <functional>
#include <vector>

namespace dtf::core {

/// One iteration of the loop: the reward weights and margin learned per sub-mission from all the policies so
/// far, the controller designed for them, its feature means and its distances to the demonstrations.
struct LearningIteration {
    int iteration = 0;                        ///< 0: the random initial controller
    std::vector<std::vector<double>> weights; ///< w per sub-mission (empty for iteration 0)
    std::vector<double> margins;              ///< t per sub-mission
    sim::StateMachine machine;                ///< the controller: one machine on every robot
    std::vector<std::vector<double>> mu;      ///< mu(pi) per sub-mission
    std::vector<double> distances;            ///< d per sub-mission
    double l2 = 0.0;                          ///< sqrt(sum d^2)
};

/// Apprenticeship learning as DemoTuttiFrutti does it (docs/model.md, "Apprenticeship learning"):
/// start from one random controller; then, a fixed number of times, learn w per sub-mission by the
/// max-margin step against every policy so far, design a controller for those rewards, estimate its
/// feature means, and add them to the history. The result is the controller with the smallest L2 over all
/// iterations (the initial one included).
///
/// The designer and the estimator are given as functions, so the loop knows nothing of simulations or
/// tuners (the design methods plug in Iterated F-race and the simulator; the tests plug in toys).
class ApprenticeshipLearning {
public:
    /// The feature means per sub-mission of a controller.
    using Estimator = std::function<std::vector<std::vector<double>>(const sim::StateMachine& machine)>;
    /// A machine designed for the given weights per sub-mission; `iteration` counts from 1.
    using Designer =
        std::function<sim::StateMachine(const std::vector<std::vector<double>>& weights, int iteration)>;

    /// expert[k]: mu* of sub-mission k.
    ApprenticeshipLearning(std::vector<std::vector<double>> expert, Estimator estimate, Designer design);

    /// Runs iteration 0 with `initial` and then `iterations` learning iterations; `onIteration`, when
    /// given, sees each one as it is done (to log it, checkpoint, report progress).
    std::vector<LearningIteration> run(const sim::StateMachine& initial, int iterations,
                                       const std::function<void(const LearningIteration&)>& onIteration = {});

    /// The iteration with the smallest L2 (the first of equals).
    static const LearningIteration& best(const std::vector<LearningIteration>& history);

private:
    LearningIteration measure(int iteration, sim::StateMachine machine);

    std::vector<std::vector<double>> expert_;
    Estimator estimate_;
    Designer design_;
};

} // namespace dtf::core
