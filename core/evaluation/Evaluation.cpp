// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/evaluation/Evaluation.h"

#include "base/ParallelFor.h"
#include "core/evaluation/MissionRun.h"
#include "core/features/FeatureMap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace dtf::core {

std::uint64_t runSeed(std::uint64_t seed, int run) {
    // splitmix64 of the pair: well-mixed, and run 0 of seed s differs from run 1 of seed s - 1.
    std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(run) + 0x632BE59BD9B4E019ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

std::vector<double> demonstrationFeatures(const Mission& mission, const Demonstration& d) {
    return FeatureMap::of(d.robots, mission.floor);
}

std::vector<double> demonstrationMean(const Mission& mission, const SubMission& sub) {
    std::vector<double> mean;
    for (const Demonstration& d : sub.demonstrations) {
        const std::vector<double> phi = demonstrationFeatures(mission, d);
        if (mean.empty()) {
            mean.assign(phi.size(), 0.0);
        }
        for (std::size_t i = 0; i < phi.size(); ++i) {
            mean[i] += phi[i];
        }
    }
    for (double& v : mean) {
        v /= static_cast<double>(sub.demonstrations.size());
    }
    return mean;
}

RunFeatures simulateFeatures(const Mission& mission, const sim::Arena& arena,
                             const sim::ControllerFactory& controllers, std::uint64_t seed) {
    return MissionRun(mission, arena).features(controllers, seed);
}

namespace {
/// The seeds of an evaluation's runs, checked.
std::vector<std::uint64_t> seedsOf(const EvaluationSettings& settings) {
    if (settings.runs < 1) {
        throw std::invalid_argument("an evaluation needs at least one run");
    }
    std::vector<std::uint64_t> seeds(static_cast<std::size_t>(settings.runs));
    for (int k = 0; k < settings.runs; ++k) {
        seeds[static_cast<std::size_t>(k)] = runSeed(settings.seed, k);
    }
    return seeds;
}

/// d per sub-mission and L2 from the runs' feature vectors; the sums go in run order.
void score(const Mission& mission, Evaluation& e) {
    double sum2 = 0.0;
    for (std::size_t s = 0; s < mission.subMissions.size(); ++s) {
        SubMissionScore sub;
        sub.label = mission.subMissions[s].label;
        sub.target = demonstrationMean(mission, mission.subMissions[s]);
        sub.mean.assign(sub.target.size(), 0.0);
        for (const auto& run : e.runs) {
            for (std::size_t i = 0; i < sub.mean.size(); ++i) {
                sub.mean[i] += run[s][i];
            }
        }
        for (double& v : sub.mean) {
            v /= static_cast<double>(e.runs.size());
        }
        sub.distance = featureDistance(sub.mean, sub.target);
        sum2 += sub.distance * sub.distance;
        e.subMissions.push_back(std::move(sub));
    }
    e.l2 = std::sqrt(sum2);
}

/// simulate(seed) for each run on `settings.threads` threads, scored.
template <typename Simulate>
Evaluation evaluateOnThreads(const Mission& mission, const EvaluationSettings& settings,
                             const Simulate& simulate) {
    Evaluation e;
    e.seeds = seedsOf(settings);
    const int cores = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    e.threads = std::clamp(settings.threads > 0 ? settings.threads : cores, 1, settings.runs);
    e.runs.resize(e.seeds.size());
    // Each run writes only its own slot.
    base::parallelFor(e.seeds.size(), e.threads, [&](std::size_t k) { e.runs[k] = simulate(e.seeds[k]); });
    score(mission, e);
    return e;
}
} // namespace

Evaluation evaluate(const Mission& mission, const sim::ControllerFactory& controllers,
                    const EvaluationSettings& settings) {
    MissionRun run(mission); // one arena (and lead-in cache) for every run
    return evaluateOnThreads(mission, settings,
                             [&](std::uint64_t seed) { return run.features(controllers, seed); });
}

Evaluation evaluate(const Mission& mission, const ControllerDescription& designed,
                    const EvaluationSettings& settings) {
    MissionRun run(mission);
    (void)run.controller(designed); // one that cannot follow the lead-in fails here, not in every thread
    return evaluateOnThreads(mission, settings,
                             [&](std::uint64_t seed) { return run.features(designed, seed); });
}

Evaluation evaluate(SimulationPool& pool, int missionId, const Mission& mission,
                    const ControllerDescription& controller, const EvaluationSettings& settings) {
    Evaluation e;
    e.seeds = seedsOf(settings);
    std::vector<SimulationJob> jobs;
    for (const std::uint64_t seed : e.seeds) {
        jobs.push_back({missionId, controller, seed});
    }
    e.runs = pool.run(jobs);
    e.threads = 0;
    score(mission, e);
    return e;
}

} // namespace dtf::core
