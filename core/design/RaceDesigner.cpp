// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/RaceDesigner.h"

#include "core/control/FsmString.h"
#include "core/control/ParameterSpace.h"
#include "core/evaluation/Evaluation.h"
#include "sim/control/StateMachineController.h"

#include <numeric>
#include <stdexcept>

namespace dtf::core::design {

RaceDesigner::RaceDesigner(Mission mission, tuning::Scenario scenario, Objective objective)
    : mission_(std::move(mission)), arena_(mission_.arena()), scenario_(scenario), objective_(objective) {
    if (mission_.subMissions.empty()) {
        throw std::invalid_argument("mission " + mission_.name + " has no sub-mission to design for");
    }
}

const tuning::TuningSpace& RaceDesigner::space() {
    static const tuning::TuningSpace s =
        tuning::TuningSpace::parse(ParameterSpace::tuttiFrutti().iraceParameterFile(), "tuttifrutti");
    return s;
}

tuning::Scenario RaceDesigner::scenarioFor(Objective objective) {
    tuning::Scenario s;
    s.digits = 2;
    if (objective == Objective::ByRank) {
        // The public rank-based scenario: instances in file order, each at most once, tests every 2.
        s.firstTest = 10;
        s.eachTest = 2;
        s.elitistNewInstances = 10;
        s.deterministic = true;
        s.sampleInstances = false;
    }
    return s;
}

int RaceDesigner::instanceCount() const {
    if (objective_ == Objective::WeightedSum) {
        return 1;
    }
    // Every entry a new instance: as many as the budget could ever use, in whole simulations.
    const long long k = static_cast<long long>(mission_.subMissions.size());
    const long long pairs = (scenario_.maxExperiments + k - 1) / k;
    return static_cast<int>(std::min<long long>(pairs * k, 1 << 30));
}

long long RaceDesigner::minimumBudget() const {
    return tuning::IteratedRace(space(), scenario_, instanceCount()).minimumBudget();
}

double RaceDesigner::cost(const std::string& fsm, const std::vector<std::vector<double>>& weights,
                          int instance, std::uint64_t seed) const {
    const std::size_t k = mission_.subMissions.size();
    const bool byRank = objective_ == Objective::ByRank;
    const std::uint64_t simulationSeed =
        byRank ? runSeed(scenario_.seed, instance / static_cast<int>(k)) : seed;
    const auto phi = simulateFeatures(
        mission_, arena_, sim::StateMachineController::factory(parseFsmString(fsm)), simulationSeed);
    const auto reward = [&](std::size_t s) {
        return std::inner_product(weights[s].begin(), weights[s].end(), phi[s].begin(), 0.0);
    };
    if (byRank) {
        return -reward(static_cast<std::size_t>(instance) % k);
    }
    double sum = 0.0;
    for (std::size_t s = 0; s < k; ++s) {
        sum += reward(s);
    }
    return -sum / static_cast<double>(k);
}

RaceDesigner::Outcome RaceDesigner::design(const std::vector<std::vector<double>>& weights) {
    if (weights.size() != mission_.subMissions.size()) {
        throw std::invalid_argument("race design: " + std::to_string(weights.size()) +
                                    " reward vectors for " + std::to_string(mission_.subMissions.size()) +
                                    " sub-missions");
    }
    tuning::IteratedRace race(space(), scenario_, instanceCount());
    if (!log_.empty()) {
        race.setLog(log_);
    }
    if (progress_) {
        race.onProgress(progress_);
    }
    race.setStopToken(stop_);
    const tuning::TuningSpace& sp = space();
    const int digits = scenario_.digits;
    const tuning::TuningResult r =
        race.run([&](const tuning::Configuration& c, int, int instance, std::uint64_t seed) {
            return cost(sp.commandLine(c, digits), weights, instance, seed);
        });
    Outcome out;
    out.used = r.used;
    out.cancelled = r.cancelled;
    if (!r.cancelled) {
        out.fsm = sp.commandLine(r.best(), digits);
    }
    return out;
}

} // namespace dtf::core::design
