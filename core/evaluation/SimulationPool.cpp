// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/evaluation/SimulationPool.h"

#include "base/ParallelFor.h"
#include "core/control/ControllerFile.h"

#include <stdexcept>
#include <thread>

namespace dtf::core {

RunFeatures simulateJob(const Mission& mission, const sim::Arena& arena,
                        const ControllerDescription& controller, std::uint64_t seed) {
    return MissionRun(mission, arena).features(controller, seed);
}

LocalSimulationPool::LocalSimulationPool(int threads)
    : threads_(threads > 0 ? threads : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()))) {
}

LocalSimulationPool::~LocalSimulationPool() = default;

int LocalSimulationPool::addMission(const Mission& mission) {
    missions_.emplace_back(mission);
    return static_cast<int>(missions_.size()) - 1;
}

std::vector<RunFeatures> LocalSimulationPool::run(const std::vector<SimulationJob>& jobs,
                                                  std::stop_token stop) {
    std::vector<RunFeatures> out(jobs.size());
    for (const SimulationJob& j : jobs) {
        if (j.mission < 0 || j.mission >= static_cast<int>(missions_.size())) {
            throw std::out_of_range("simulation job for unknown mission " + std::to_string(j.mission));
        }
    }
    base::parallelFor(jobs.size(), threads_, [&](std::size_t i) {
        if (stop.stop_requested()) {
            return;
        }
        out[i] =
            missions_[static_cast<std::size_t>(jobs[i].mission)].features(jobs[i].controller, jobs[i].seed);
    });
    return out;
}

std::string LocalSimulationPool::describe() const {
    return std::to_string(threads_) + (threads_ == 1 ? " thread" : " threads");
}

} // namespace dtf::core
