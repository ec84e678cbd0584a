// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"
#include "core/mission/Mission.h"

#include <cstdint>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace dtf::core {

/// Where a mission's lead-in (Mission::leadIn) leaves the robots, for each run of the mission.
///
/// The lead-in of the run of seed s is simulated with a seed of its own drawn from s, so a run is still
/// fixed by its seed alone, wherever it runs. A race sends the same seeds again and again (its instances),
/// so the poses are kept per seed: a design pays for one lead-in per instance, not one per experiment.
class LeadInStarts {
public:
    /// The mission must have a lead-in.
    explicit LeadInStarts(const Mission& mission);

    /// The lead-in's final poses for the mission run of `seed`. Safe to call from several threads.
    std::vector<sim::Pose> poses(std::uint64_t seed);
    /// How many lead-ins have been simulated (distinct seeds asked for).
    long long simulated() const;
    /// The lead-in's controller.
    const ControllerDescription& controller() const { return controller_; }

    /// The seed of the lead-in of the mission run of `seed`.
    static std::uint64_t leadInSeed(std::uint64_t seed);

private:
    Mission leadIn_;
    sim::Arena arena_;
    ControllerDescription controller_;
    mutable std::mutex mutex_;
    std::unordered_map<std::uint64_t, std::vector<sim::Pose>> cache_;
};

/// The controller that runs in the mission: `designed` itself, or, with a lead-in, the lead-in's machine
/// switched to `designed`'s (which must be a single machine) when the robot sees blue.
ControllerDescription controllerIn(const Mission& mission, const ControllerDescription& designed,
                                   const LeadInStarts* starts = nullptr);

/// The start of the mission run of `seed`: the mission's own start, or, with a lead-in, where the lead-in
/// leaves the robots (from `starts` when given, else simulated here).
sim::StartDistribution startOf(const Mission& mission, std::uint64_t seed, LeadInStarts* starts = nullptr);

} // namespace dtf::core
