// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"
#include "core/mission/Mission.h"
#include "sim/Simulation.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace dtf::core {

/// What one run yields: the feature vector at the end of each sub-mission.
using RunFeatures = std::vector<std::vector<double>>;

/// A mission as every runner runs it (the pools and so the MPI workers, `dtf evaluate`, `dtf simulate
/// --mission`, the replay): for the run of a seed, the simulation settings and the controller that runs.
///
/// Without a lead-in that is the mission's own start and the designed controller. With one (Mission::leadIn,
/// DTF-2SO-seq's second loop, docs/model.md, "Design methods"), the run starts where the lead-in's machine
/// leaves the swarm after its own stretch, and each robot runs that machine until its camera sees blue,
/// then the designed one. The lead-in of the run of seed s is simulated from a seed of its own drawn from
/// s, so a run is fixed by its seed alone, wherever it runs. A race sends the same seeds again and again
/// (its instances), so the lead-in's poses are kept per seed: one lead-in per seed, not one per run.
///
/// Every member may be called from several threads at once (the pools do).
class MissionRun {
public:
    /// Throws std::invalid_argument when the lead-in's machine is not a valid state machine.
    explicit MissionRun(Mission mission);
    /// With the mission's arena already built (it costs as much as a short run to build).
    MissionRun(Mission mission, sim::Arena arena);
    MissionRun(const MissionRun&) = delete;
    MissionRun& operator=(const MissionRun&) = delete;
    ~MissionRun();

    const Mission& mission() const { return mission_; }
    const sim::Arena& arena() const { return arena_; }

    /// The settings of the run of `seed`: the mission's robots, steps, capture steps (the sub-missions'
    /// ends), the seed, the default noise, and its start, or, with a lead-in, the poses the lead-in leaves
    /// (simulated the first time a seed is asked for).
    sim::SimulationSettings settings(std::uint64_t seed);
    /// The controller that runs: `designed`, or, with a lead-in, the lead-in's machine switched to
    /// `designed`'s, which must then be a single machine (else std::invalid_argument).
    ControllerDescription controller(const ControllerDescription& designed) const;

    /// The feature vectors of the run of `seed` of `designed`.
    RunFeatures features(const ControllerDescription& designed, std::uint64_t seed);
    /// The same for controllers given as a factory, which run as they are: only for a mission without a
    /// lead-in (a factory cannot be switched to), else std::invalid_argument.
    RunFeatures features(const sim::ControllerFactory& controllers, std::uint64_t seed);

    /// Where the lead-in of the run of `seed` leaves the robots (a mission with a lead-in only, else
    /// std::logic_error).
    std::vector<sim::Pose> leadInPoses(std::uint64_t seed);
    /// How many lead-ins this run has simulated: one per seed asked for.
    long long leadInsSimulated() const;
    /// The seed of the lead-in of the run of `seed`.
    static std::uint64_t leadInSeed(std::uint64_t seed);

private:
    struct LeadInRun;

    RunFeatures featuresOf(const sim::SimulationSettings& settings,
                           const sim::ControllerFactory& controllers) const;

    Mission mission_;
    sim::Arena arena_;
    std::unique_ptr<LeadInRun> leadIn_; ///< null without a lead-in
};

} // namespace dtf::core
