// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/evaluation/RecordedRun.h"

#include "core/evaluation/LeadInStarts.h"

#include <optional>

namespace dtf::core {

sim::Recording recordRun(const Mission& mission, const ControllerDescription& controller,
                         std::uint64_t seed) {
    // One lead-in (its arena and controller) serves both the start and the controller.
    std::optional<LeadInStarts> leadIn;
    if (mission.leadIn) {
        leadIn.emplace(mission);
    }
    LeadInStarts* starts = leadIn ? &*leadIn : nullptr;
    sim::SimulationSettings settings;
    settings.seed = seed;
    settings.robotCount = Mission::kRobots;
    settings.steps = mission.steps();
    settings.start = startOf(mission, seed, starts);
    settings.captureSteps = mission.endSteps();
    sim::Simulation simulation(mission.arena(), settings,
                               controllerIn(mission, controller, starts).factory());
    sim::RecordingCollector collector;
    simulation.setObserver(&collector);
    simulation.run();
    return collector.take();
}

} // namespace dtf::core
