// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/RaceDesigner.h"

#include "core/control/ControllerFile.h"
#include "core/control/ParameterSpace.h"
#include "core/evaluation/Evaluation.h"

#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

namespace dtf::core {

RaceDesigner::RaceDesigner(SimulationPool& pool, int missionId, Mission mission, Scenario scenario,
                           Objective objective)
    : pool_(pool), missionId_(missionId), mission_(std::move(mission)), scenario_(scenario),
      objective_(objective) {
    if (mission_.subMissions.empty()) {
        throw std::invalid_argument("mission " + mission_.name + " has no sub-mission to design for");
    }
}

const TuningSpace& RaceDesigner::space() {
    return ParameterSpace::tuttiFrutti().space();
}

Scenario RaceDesigner::scenarioFor(Objective objective) {
    Scenario s;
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

std::uint64_t RaceDesigner::simulationSeed(int instance, std::uint64_t raceSeed) const {
    if (objective_ == Objective::ByRank) {
        return runSeed(scenario_.seed, instance / static_cast<int>(mission_.subMissions.size()));
    }
    return raceSeed;
}

double RaceDesigner::cost(Objective objective, const RunFeatures& phi,
                          const std::vector<std::vector<double>>& weights, int instance) {
    const std::size_t k = phi.size();
    const auto reward = [&](std::size_t s) {
        return std::inner_product(weights[s].begin(), weights[s].end(), phi[s].begin(), 0.0);
    };
    if (objective == Objective::ByRank) {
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
    twins_.clear();
    IteratedRace race(space(), scenario_, instanceCount());
    if (!log_.empty()) {
        race.setLog(log_);
    }
    if (progress_) {
        race.onProgress(progress_);
    }
    race.setStopToken(stop_);
    race.setInitialConfigurations(initial_);
    const ParameterSpace& machines = ParameterSpace::tuttiFrutti();
    const TuningResult r = race.run(BatchTargetFunction([&](const std::vector<ExperimentRequest>& requests) {
        // Each configuration straight into the machine it stands for: no text between the race and the
        // simulation.
        // One simulation per configuration and simulation seed. The rank-based race's instances k i ..
        // k i + k - 1 are the k sub-missions of one simulation: its race asks for them in consecutive steps
        // (one instance per step), so the features of a step are kept for the steps of the other
        // sub-missions of the same simulation, and then dropped. A simulation is a pure function of the
        // controller and the seed, so every cost is the one its own simulation would give.
        const int k = static_cast<int>(mission_.subMissions.size());
        std::vector<SimulationJob> jobs;
        std::vector<std::size_t> jobOf(requests.size());
        std::vector<const RunFeatures*> known(requests.size(), nullptr); // each request's features
        std::map<std::pair<int, std::uint64_t>, std::size_t> simulated;
        for (std::size_t n = 0; n < requests.size(); ++n) {
            const ExperimentRequest& q = requests[n];
            const std::uint64_t seed = simulationSeed(q.instance, q.seed);
            if (const auto kept = twins_.find({q.configurationId, seed}); kept != twins_.end()) {
                known[n] = &kept->second;
                continue;
            }
            const auto [it, added] = simulated.try_emplace({q.configurationId, seed}, jobs.size());
            if (added) {
                ControllerDescription c;
                c.first = machines.toMachine(*q.configuration);
                jobs.push_back({missionId_, std::move(c), seed});
            }
            jobOf[n] = it->second;
        }
        const std::vector<RunFeatures> phi = pool_.run(jobs, stop_);
        if (stop_.stop_requested()) {
            return std::vector<double>(requests.size(), 0.0); // the race drops the step (IteratedRace)
        }
        std::vector<double> costs;
        for (std::size_t n = 0; n < requests.size(); ++n) {
            if (known[n] == nullptr) {
                known[n] = &phi[jobOf[n]];
            }
            costs.push_back(cost(objective_, *known[n], weights, requests[n].instance));
        }
        if (objective_ == Objective::ByRank) {
            // Keep this step's simulations for their other sub-missions, and only those: anything older
            // belongs to simulations whose instances are done (a miss only costs a simulation again).
            std::map<std::pair<int, std::uint64_t>, RunFeatures> next;
            for (std::size_t n = 0; n < requests.size(); ++n) {
                const ExperimentRequest& q = requests[n];
                if (q.instance % k != k - 1) {
                    next.try_emplace({q.configurationId, simulationSeed(q.instance, q.seed)}, *known[n]);
                }
            }
            twins_ = std::move(next);
        }
        return costs;
    }));
    Outcome out;
    out.used = r.used;
    out.cancelled = r.cancelled;
    // Counted over every experiment of the race, those a resumed race replayed from its log included.
    std::set<std::pair<int, std::uint64_t>> simulations;
    for (const Experiment& e : r.experiments) {
        const std::uint64_t seed = simulationSeed(e.instance, e.seed);
        simulations.emplace(e.configuration, seed);
        out.seeds.insert(seed);
    }
    out.simulations = objective_ == Objective::ByRank ? static_cast<long long>(simulations.size())
                                                      : static_cast<long long>(r.experiments.size());
    if (!r.cancelled) {
        out.machine = machines.toMachine(r.best());
        for (int id : r.elites) {
            out.elites.push_back(r.configurations[static_cast<std::size_t>(id - 1)]);
        }
    }
    return out;
}

} // namespace dtf::core
