// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/evaluation/RecordedRun.h"

#include "core/evaluation/LeadInStarts.h"

namespace dtf::core {

sim::Recording recordRun(const Mission& mission, const ControllerDescription& controller,
                         std::uint64_t seed) {
    sim::SimulationSettings settings;
    settings.seed = seed;
    settings.robotCount = Mission::kRobots;
    settings.steps = mission.steps();
    settings.start = startOf(mission, seed);
    settings.captureSteps = mission.endSteps();
    sim::Simulation simulation(mission.arena(), settings, controllerIn(mission, controller).factory());
    sim::RecordingCollector collector;
    simulation.setObserver(&collector);
    simulation.run();
    return collector.take();
}

} // namespace dtf::core
