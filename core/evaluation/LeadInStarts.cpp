// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/evaluation/LeadInStarts.h"

#include "core/evaluation/Evaluation.h"
#include "sim/Simulation.h"

#include <stdexcept>

namespace dtf::core {

namespace {
constexpr int kLeadInStream = 0x1EAD; // runSeed(seed, this): the lead-in's seed
}

LeadInStarts::LeadInStarts(const Mission& mission)
    : leadIn_(mission.leadInMission()), arena_(leadIn_.arena()) {
    controller_.first = mission.leadIn->machine;
}

std::uint64_t LeadInStarts::leadInSeed(std::uint64_t seed) {
    return runSeed(seed, kLeadInStream);
}

std::vector<sim::Pose> LeadInStarts::poses(std::uint64_t seed) {
    {
        const std::lock_guard lock(mutex_);
        const auto it = cache_.find(seed);
        if (it != cache_.end()) {
            return it->second;
        }
    }
    // Simulated outside the lock: two threads asking for one new seed both simulate it, to the same poses.
    sim::SimulationSettings s;
    s.robotCount = Mission::kRobots;
    s.steps = leadIn_.steps();
    s.seed = leadInSeed(seed);
    s.start = leadIn_.start;
    sim::Simulation simulation(arena_, s, controller_.factory());
    simulation.run();
    std::vector<sim::Pose> poses = simulation.poses();
    const std::lock_guard lock(mutex_);
    cache_.emplace(seed, poses);
    return poses;
}

long long LeadInStarts::simulated() const {
    const std::lock_guard lock(mutex_);
    return static_cast<long long>(cache_.size());
}

ControllerDescription controllerIn(const Mission& mission, const ControllerDescription& designed,
                                   const LeadInStarts* starts) {
    if (!mission.leadIn) {
        return designed;
    }
    if (designed.switched()) {
        throw std::invalid_argument("mission " + mission.name +
                                    " has a lead-in: its controller must be a single state machine");
    }
    ControllerDescription c;
    c.first = starts != nullptr ? starts->controller().first : LeadInStarts(mission).controller().first;
    c.second = designed.first;
    c.modules = designed.modules;
    return c;
}

sim::StartDistribution startOf(const Mission& mission, std::uint64_t seed, LeadInStarts* starts) {
    if (!mission.leadIn) {
        return mission.start;
    }
    if (starts != nullptr) {
        return sim::StartDistribution::continued(starts->poses(seed));
    }
    LeadInStarts here(mission);
    return sim::StartDistribution::continued(here.poses(seed));
}

} // namespace dtf::core
