// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/evaluation/MissionRun.h"

#include "core/evaluation/Evaluation.h"
#include "core/features/FeatureMap.h"
#include "sim/control/StateMachineController.h"

#include <algorithm>
#include <exception>
#include <future>
#include <mutex>
#include <stdexcept>
#include <unordered_map>

namespace dtf::core {

namespace {
constexpr int kLeadInStream = 0x1EAD; // runSeed(seed, this): the lead-in's seed
}

/// The lead-in as a mission of its own, its machine, and its final poses per seed.
struct MissionRun::LeadInRun {
    Mission mission;
    sim::Arena arena;
    sim::ControllerFactory controllers;
    std::mutex mutex;
    // A future per seed: the first thread to ask for a seed simulates it, the others wait for its poses, so
    // each lead-in is simulated once.
    std::unordered_map<std::uint64_t, std::shared_future<std::vector<sim::Pose>>> poses;

    explicit LeadInRun(const Mission& m) : mission(m.leadInMission()), arena(mission.arena()) {
        try {
            controllers = sim::StateMachineController::factory(m.leadIn->machine);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument("mission " + m.name + ": the lead-in's machine: " + e.what());
        }
    }

    std::vector<sim::Pose> simulate(std::uint64_t seed) const {
        sim::SimulationSettings s;
        s.robotCount = Mission::kRobots;
        s.steps = mission.steps();
        s.seed = MissionRun::leadInSeed(seed);
        s.start = mission.start;
        sim::Simulation simulation(arena, s, controllers);
        simulation.run();
        return simulation.poses();
    }
};

MissionRun::MissionRun(Mission mission) : MissionRun(mission, mission.arena()) {
}

MissionRun::MissionRun(Mission mission, sim::Arena arena)
    : mission_(std::move(mission)), arena_(std::move(arena)),
      leadIn_(mission_.leadIn ? std::make_unique<LeadInRun>(mission_) : nullptr) {
}

MissionRun::~MissionRun() = default;

std::uint64_t MissionRun::leadInSeed(std::uint64_t seed) {
    return runSeed(seed, kLeadInStream);
}

std::vector<sim::Pose> MissionRun::leadInPoses(std::uint64_t seed) {
    if (!leadIn_) {
        throw std::logic_error("mission " + mission_.name + " has no lead-in");
    }
    std::promise<std::vector<sim::Pose>> promise;
    std::shared_future<std::vector<sim::Pose>> poses;
    bool mine = false;
    {
        const std::lock_guard lock(leadIn_->mutex);
        const auto [it, added] = leadIn_->poses.try_emplace(seed);
        if (added) {
            it->second = promise.get_future().share();
            mine = true;
        }
        poses = it->second;
    }
    if (mine) { // simulated outside the lock: other seeds go on meanwhile
        try {
            promise.set_value(leadIn_->simulate(seed));
        } catch (...) {
            promise.set_exception(std::current_exception());
        }
    }
    return poses.get();
}

long long MissionRun::leadInsSimulated() const {
    if (!leadIn_) {
        return 0;
    }
    const std::lock_guard lock(leadIn_->mutex);
    return static_cast<long long>(leadIn_->poses.size());
}

sim::SimulationSettings MissionRun::settings(std::uint64_t seed) {
    sim::SimulationSettings s;
    s.robotCount = Mission::kRobots;
    s.steps = mission_.steps();
    s.seed = seed;
    s.start = leadIn_ ? sim::StartDistribution::continued(leadInPoses(seed)) : mission_.start;
    s.captureSteps = mission_.endSteps();
    return s;
}

ControllerDescription MissionRun::controller(const ControllerDescription& designed) const {
    if (!leadIn_) {
        return designed;
    }
    if (designed.switched()) {
        throw std::invalid_argument("mission " + mission_.name +
                                    " has a lead-in: its controller must be a single state machine");
    }
    ControllerDescription c;
    c.first = mission_.leadIn->machine;
    c.second = designed.first;
    c.modules = designed.modules;
    return c;
}

RunFeatures MissionRun::features(const ControllerDescription& designed, std::uint64_t seed) {
    return featuresOf(settings(seed), controller(designed).factory());
}

RunFeatures MissionRun::features(const sim::ControllerFactory& controllers, std::uint64_t seed) {
    if (leadIn_) {
        throw std::invalid_argument("mission " + mission_.name +
                                    " has a lead-in: its controller must be given as a state machine, which "
                                    "runs after the lead-in's");
    }
    return featuresOf(settings(seed), controllers);
}

RunFeatures MissionRun::featuresOf(const sim::SimulationSettings& s,
                                   const sim::ControllerFactory& controllers) const {
    sim::Simulation simulation(arena_, s, controllers);
    simulation.run();
    RunFeatures out;
    for (const int step : s.captureSteps) {
        const auto it = std::find_if(simulation.captures().begin(), simulation.captures().end(),
                                     [step](const sim::Capture& c) { return c.step == step; });
        if (it == simulation.captures().end()) {
            throw std::logic_error("no capture at step " + std::to_string(step));
        }
        std::vector<sim::Vec2> positions;
        for (const sim::Pose& p : it->poses) {
            positions.push_back(p.position);
        }
        out.push_back(FeatureMap::of(positions, mission_.floor));
    }
    return out;
}

} // namespace dtf::core
