// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/evaluation/RecordedRun.h"

#include "core/evaluation/MissionRun.h"

namespace dtf::core {

sim::Recording recordRun(const Mission& mission, const ControllerDescription& controller,
                         std::uint64_t seed) {
    MissionRun run(mission);
    const sim::ControllerFactory controllers = run.controller(controller).factory();
    sim::Simulation simulation(run.arena(), run.settings(seed), controllers);
    sim::RecordingCollector collector;
    simulation.setObserver(&collector);
    simulation.run();
    return collector.take();
}

} // namespace dtf::core
