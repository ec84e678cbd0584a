// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/evaluation/SimulationPool.h"
#include "core/mission/Mission.h"
#include "core/tuning/IteratedRace.h"

#include <functional>
#include <map>
#include <set>
#include <stop_token>
#include <string>
#include <vector>

namespace dtf::core {

/// One Iterated F-race that designs a TuttiFrutti PFSM for learned rewards on a mission: each experiment
/// is one simulation with the seed the race gives it, its cost the negated reward of the swarm's
/// positions at the end of each sub-mission.
///
/// - Weighted sum (DTF-MO, and DTF-2SO on a one-sub-mission mission): one instance, the mission; cost
///   -(w1 . phi1 + ... + wK . phiK) / K.
/// - By rank (DTF-MO-rank): instance i is sub-mission i mod K of simulation i / K, whose seed all K
///   instances share; cost -wk . phik. The race then compares candidates by their ranks per sub-mission.
class RaceDesigner {
public:
    enum class Objective { WeightedSum, ByRank };

    /// The race's simulations run in `pool`, which knows the mission as `missionId`.
    RaceDesigner(SimulationPool& pool, int missionId, Mission mission, Scenario scenario,
                 Objective objective);

    /// The TuttiFrutti space (ParameterSpace::tuttiFrutti()).
    static const TuningSpace& space();
    /// The scenario settings of the public Demo-Fruit code for each objective (docs/model.md, "Design
    /// methods").
    static Scenario scenarioFor(Objective objective);
    /// The instances the race gets (K x the pairs the budget can use, for ByRank).
    int instanceCount() const;

    /// The experiment log and its checkpoint (resumed when the log exists).
    void setLog(std::string path) { log_ = std::move(path); }
    void onProgress(std::function<void(const TuningProgress&)> f) { progress_ = std::move(f); }
    void setStopToken(std::stop_token t) { stop_ = std::move(t); }
    /// Configurations the race's first iteration races before any it draws (irace's initial
    /// configurations): a warm start from an earlier race's elites.
    void setInitialConfigurations(std::vector<Configuration> c) { initial_ = std::move(c); }

    struct Outcome {
        sim::StateMachine machine;         ///< the best of the last iteration's elites
        std::vector<Configuration> elites; ///< the final elites, best first
        long long used = 0;                ///< experiments of the race
        /// Simulations the race's experiments need, as a race run from start to end runs them (one per
        /// experiment; one per pair of twin instances for ByRank), whether run here or replayed from the
        /// log.
        long long simulations = 0;
        /// The distinct simulation seeds of its experiments: the runs of the mission a lead-in precedes.
        std::set<std::uint64_t> seeds;
        bool cancelled = false;
    };
    /// weights[k]: w of sub-mission k (each the length of a feature vector).
    Outcome design(const std::vector<std::vector<double>>& weights);

    /// The cost of an experiment from its simulation's feature vectors (exposed for tests).
    static double cost(Objective objective, const RunFeatures& phi,
                       const std::vector<std::vector<double>>& weights, int instance);
    /// The seed of the simulation of an experiment: the race's, or for ByRank the one its sub-missions share.
    std::uint64_t simulationSeed(int instance, std::uint64_t raceSeed) const;

private:
    SimulationPool& pool_;
    int missionId_;
    Mission mission_;
    Scenario scenario_;
    Objective objective_;
    std::string log_;
    std::function<void(const TuningProgress&)> progress_;
    std::stop_token stop_;
    std::vector<Configuration> initial_;
    /// Rank-based races: the features of the last step's simulations, by configuration and seed, for the
    /// instances of their other sub-missions.
    std::map<std::pair<int, std::uint64_t>, RunFeatures> twins_;
};

} // namespace dtf::core
