// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench/workload/WorkloadRun.h"

#include "bench/ThreadCpuTime.h"
#include "core/control/FsmString.h"
#include "sim/control/StateMachineController.h"

#include <cstring>

namespace dtf::bench {

namespace {
/// FNV-1a, byte by byte (a whole word at a time would let two sign flips cancel).
void mix(std::uint64_t& h, double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    for (int byte = 0; byte < 8; ++byte, bits >>= 8) {
        h = (h ^ (bits & 0xffu)) * 0x100000001b3ull;
    }
}

int closePairs(const sim::Simulation& s) {
    int pairs = 0;
    for (int i = 0; i < s.robotCount(); ++i) {
        for (int j = i + 1; j < s.robotCount(); ++j) {
            pairs += (s.robot(i).position - s.robot(j).position).length() < 0.08;
        }
    }
    return pairs;
}
} // namespace

void hashStep(const sim::Simulation& s, std::uint64_t& h) {
    for (int i = 0; i < s.robotCount(); ++i) {
        const sim::RobotBody& b = s.robot(i);
        const sim::ReferenceModel3& m = s.referenceModel(i);
        for (double v : {b.position.x, b.position.y, b.heading, m.proximityVector().x, m.proximityVector().y,
                         m.groundValue(), static_cast<double>(m.neighbourCount()), m.neighbourAttraction().x,
                         m.neighbourAttraction().y}) {
            mix(h, v);
        }
        for (int c = 0; c < sim::kColourCount; ++c) {
            const auto colour = static_cast<sim::Colour>(c);
            mix(h, m.colourBlobCount(colour));
            mix(h, m.colourVector(colour).x);
            mix(h, m.colourVector(colour).y);
        }
    }
}

WorkloadRun runWorkloadExperiment(const WorkloadExperiment& x, bool profile, std::uint64_t* hash) {
    sim::Arena arena = sim::Arena::paperHexagon();
    arena.setSchedule(sim::WallSchedule(x.walls));
    sim::SimulationSettings settings;
    settings.steps = x.steps;
    settings.seed = x.seed;
    settings.captureSteps = {x.steps};
    settings.profile = profile;
    sim::Simulation simulation(arena, settings,
                               sim::StateMachineController::factory(core::parseFsmString(x.fsm)));
    WorkloadRun out;
    if (!profile && hash == nullptr) {
        const double start = threadCpuSeconds();
        simulation.run();
        out.cpuSeconds = threadCpuSeconds() - start;
        return out;
    }
    long long pairs = 0;
    while (simulation.stepsDone() < settings.steps) {
        simulation.step();
        if (profile) {
            pairs += closePairs(simulation);
        }
        if (hash != nullptr) {
            hashStep(simulation, *hash);
        }
    }
    out.profile = simulation.profile();
    out.crowding = static_cast<double>(pairs) / settings.steps;
    return out;
}

} // namespace dtf::bench
