// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/evaluation/SimulationPool.h"
#include "core/mission/Mission.h"
#include "sim/control/RobotController.h"

#include <cstdint>
#include <string>
#include <vector>

namespace dtf::core {

struct EvaluationSettings {
    int runs = 10;          ///< simulations, each from its own seed
    std::uint64_t seed = 1; ///< run k uses runSeed(seed, k)
    int threads = 0;        ///< 0: every core
};

/// How close a controller brings the swarm to the demonstrations of one sub-mission.
struct SubMissionScore {
    std::string label;
    std::vector<double> target; ///< mu*: mean feature vector of the demonstrations
    std::vector<double> mean;   ///< mu(pi): mean feature vector of the runs at the sub-mission's end
    double distance = 0.0;      ///< d = |mu(pi) - mu*|
};

/// A controller's score on a mission: d per sub-mission and L2 = sqrt(sum d^2) (docs/model.md, "Features and
/// scores").
struct Evaluation {
    std::vector<SubMissionScore> subMissions;
    double l2 = 0.0;
    std::vector<std::uint64_t> seeds;                   ///< per run
    std::vector<std::vector<std::vector<double>>> runs; ///< [run][sub-mission] feature vector
    int threads = 1;                                    ///< how many were used
};

/// The seed of run k of an evaluation: a hash of (seed, k), so runs are independent of one another and of
/// how they are spread over threads or processes.
std::uint64_t runSeed(std::uint64_t seed, int run);

/// mu* of a sub-mission: the mean feature vector of its demonstrations on the mission's floor.
std::vector<double> demonstrationMean(const Mission& mission, const SubMission& sub);
/// The feature vector of one demonstration.
std::vector<double> demonstrationFeatures(const Mission& mission, const Demonstration& d);

/// The feature vectors (one per sub-mission) of one simulation of the mission (`arena` is its arena) with
/// the given controllers, as MissionRun runs it. A mission with a lead-in is refused (std::invalid_argument):
/// its runs hand over to a state machine, which a factory does not show (MissionRun::features).
RunFeatures simulateFeatures(const Mission& mission, const sim::Arena& arena,
                             const sim::ControllerFactory& controllers, std::uint64_t seed);

/// Runs the controller `settings.runs` times on `settings.threads` threads and scores it. The same
/// seed gives the same result, bit for bit, whatever the number of threads. The controllers run as
/// given, so a mission with a lead-in is refused (std::invalid_argument): use the next one.
Evaluation evaluate(const Mission& mission, const sim::ControllerFactory& controllers,
                    const EvaluationSettings& settings);
/// The same for a designed controller, run as MissionRun runs it: after the mission's lead-in, if any.
Evaluation evaluate(const Mission& mission, const ControllerDescription& designed,
                    const EvaluationSettings& settings);

/// The same through a pool, for a mission the pool knows as `missionId` (settings.threads is the pool's
/// business; the pool runs each job as MissionRun does).
Evaluation evaluate(SimulationPool& pool, int missionId, const Mission& mission,
                    const ControllerDescription& controller, const EvaluationSettings& settings);

} // namespace dtf::core
