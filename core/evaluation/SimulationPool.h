// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"
#include "core/evaluation/MissionRun.h"
#include "core/mission/Mission.h"

#include <cstdint>
#include <deque>
#include <stop_token>
#include <string>
#include <vector>

namespace dtf::core {

/// One simulation to run: a registered mission, the designed controller and a seed (the mission's run of
/// that seed, MissionRun).
struct SimulationJob {
    int mission = 0;
    ControllerDescription controller;
    std::uint64_t seed = 0;
};

/// Where simulations run: threads of this process, or the worker ranks of an MPI job. Everything that
/// simulates a batch (the race steps, the estimates of mu, the fresh-seed scoring) goes through one, and
/// results come back in job order whatever the order of completion, so a design does not depend on
/// where its simulations ran.
class SimulationPool {
public:
    virtual ~SimulationPool() = default;
    /// Makes a mission known to the pool (and to its workers); jobs name it by the id returned.
    virtual int addMission(const Mission& mission) = 0;
    /// Runs every job; element i of the result is job i's. Once `stop` is requested, jobs not yet begun
    /// are left out (their results empty), so that a cancel need not wait for a whole batch.
    virtual std::vector<RunFeatures> run(const std::vector<SimulationJob>& jobs,
                                         std::stop_token stop = {}) = 0;
    /// "2 threads", "MPI: 2 worker ranks x 1 thread".
    virtual std::string describe() const = 0;
};

/// Runs one simulation of a job's controller on a mission (`arena` is its arena), as every pool does in the
/// end (MissionRun::features; a lead-in is simulated here each time, not kept).
RunFeatures simulateJob(const Mission& mission, const sim::Arena& arena,
                        const ControllerDescription& controller, std::uint64_t seed);

/// The simulations on threads of this process.
class LocalSimulationPool final : public SimulationPool {
public:
    /// threads <= 0: every core.
    explicit LocalSimulationPool(int threads = 0);
    ~LocalSimulationPool() override;
    int addMission(const Mission& mission) override;
    std::vector<RunFeatures> run(const std::vector<SimulationJob>& jobs, std::stop_token stop = {}) override;
    std::string describe() const override;
    int threads() const { return threads_; }

private:
    int threads_;
    std::deque<MissionRun> missions_; // each with its arena and lead-in poses, built once
};

} // namespace dtf::core
