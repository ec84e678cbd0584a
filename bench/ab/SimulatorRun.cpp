// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// One simulation for scripts/ab-simulator.sh. This file is compiled twice, once against each simulator
// tree, with the namespace `dtf` renamed to AB_NAMESPACE (dtfA, dtfB), so both live in one program.
#include "../ThreadCpuTime.h"
#include "bench/workload/WorkloadRun.h"
#include "sim/Simulation.h"
#include "sim/control/RandomWalkController.h"

#include <cstdint>

namespace AB_NAMESPACE {

/// Runs seed's 20-robot, 120-s simulation (random walk, all sensors) and returns its thread CPU time.
/// When `hash` is not null, every step's poses and RM3 outputs (proximity, ground, neighbours and their
/// attraction, the camera's counts and vectors) are hashed into it, outside the timed part.
double runSimulation(std::uint64_t seed, std::uint64_t* hash) {
    using namespace AB_NAMESPACE::sim;
    static const Arena arena = Arena::paperHexagon();
    SimulationSettings settings;
    settings.seed = seed;
    Simulation simulation(arena, settings, RandomWalkController::factory());
    if (hash == nullptr) {
        const double start = AB_NAMESPACE::bench::threadCpuSeconds();
        simulation.run();
        return AB_NAMESPACE::bench::threadCpuSeconds() - start;
    }
    while (simulation.stepsDone() < settings.steps) {
        simulation.step();
        AB_NAMESPACE::bench::hashStep(simulation, *hash);
    }
    return 0.0;
}

namespace {
const std::vector<bench::WorkloadExperiment>& workload(const char* path) {
    static const std::vector<bench::WorkloadExperiment> w = bench::readWorkload(path);
    return w;
}
} // namespace

/// The number of experiments in a design workload (bench/workload/).
int workloadSize(const char* path) {
    return static_cast<int>(workload(path).size());
}

/// Runs experiment `index` of the workload; returns its thread CPU time, or hashes every step into `hash`
/// (untimed) when that is not null.
double runWorkload(const char* path, int index, std::uint64_t* hash) {
    const bench::WorkloadExperiment& x = workload(path)[static_cast<std::size_t>(index)];
    return bench::runWorkloadExperiment(x, false, hash).cpuSeconds;
}

/// Runs experiment `index` profiled and adds its seconds per part of the step, scaled to 120 s of
/// simulated time, to parts[0..7]: physics, neighbours, proximity, ground, range-and-bearing, camera, RM3,
/// control.
void profileWorkload(const char* path, int index, double* parts) {
    const bench::WorkloadExperiment& x = workload(path)[static_cast<std::size_t>(index)];
    const sim::StepProfile p = bench::runWorkloadExperiment(x, true).profile;
    const double scale = 1200.0 / x.steps;
    const double values[] = {p.physics,         p.neighbours, p.proximity,      p.ground,
                             p.rangeAndBearing, p.camera,     p.referenceModel, p.control};
    for (int k = 0; k < 8; ++k) {
        parts[k] += values[k] * scale;
    }
}

} // namespace AB_NAMESPACE
