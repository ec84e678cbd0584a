// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"
#include "core/evaluation/MissionRun.h"
#include "core/evaluation/SlotUsage.h"
#include "core/mission/Mission.h"

#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <stop_token>
#include <string>
#include <thread>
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
///
/// Several designs may share one pool, each calling from its own thread (an experiment does, so that one
/// design's jobs fill the slots another leaves free while it waits): every member is thread-safe, and the
/// slots take the jobs of the batch of the lowest rank first (runRanked), then the oldest.
class SimulationPool {
public:
    virtual ~SimulationPool() = default;
    /// Makes a mission known to the pool (and to its workers); jobs name it by the id returned.
    virtual int addMission(const Mission& mission) = 0;
    /// Runs every job; element i of the result is job i's. Once `stop` is requested, jobs not yet begun
    /// are left out (their results empty), so that a cancel need not wait for a whole batch.
    virtual std::vector<RunFeatures> run(const std::vector<SimulationJob>& jobs,
                                         std::stop_token stop = {}) = 0;
    /// The same, for a caller of rank `rank` among the pool's callers: free slots take the jobs of lower
    /// ranks first. The results do not depend on the rank, only how soon they come.
    virtual std::vector<RunFeatures> runRanked(const std::vector<SimulationJob>& jobs, int rank,
                                               std::stop_token stop) {
        (void)rank;
        return run(jobs, stop);
    }
    /// "2 threads", "MPI: 2 worker ranks x 1 thread".
    virtual std::string describe() const = 0;
    /// The simulations it can run at once.
    virtual int slotCount() const { return 1; }
    /// How busy its slots have been since it was made (zero when it does not measure it).
    virtual SlotUsage usage() const { return {}; }
    /// The CPU seconds the simulations of rank `rank`'s batches took (a worker rank's simulations count
    /// their wall time there, single-threaded as they are).
    virtual double cpuSecondsOf(int rank) const {
        (void)rank;
        return 0.0;
    }
    /// The CPU seconds of the simulations of this caller's batches: rank 0's for a pool used directly, a
    /// RankedPool's own rank's.
    virtual double ownCpuSeconds() const { return cpuSecondsOf(0); }
};

/// Runs one simulation of a job's controller on a mission (`arena` is its arena), as every pool does in the
/// end (MissionRun::features; a lead-in is simulated here each time, not kept).
RunFeatures simulateJob(const Mission& mission, const sim::Arena& arena,
                        const ControllerDescription& controller, std::uint64_t seed);

/// The simulations on threads of this process: `threads` workers that take one job at a time from the
/// batches waiting, the lowest rank's first, so that batches of several callers interleave job by job.
class LocalSimulationPool final : public SimulationPool {
public:
    /// threads <= 0: every core.
    explicit LocalSimulationPool(int threads = 0);
    ~LocalSimulationPool() override;
    LocalSimulationPool(const LocalSimulationPool&) = delete;
    LocalSimulationPool& operator=(const LocalSimulationPool&) = delete;

    int addMission(const Mission& mission) override;
    std::vector<RunFeatures> run(const std::vector<SimulationJob>& jobs, std::stop_token stop = {}) override;
    std::vector<RunFeatures> runRanked(const std::vector<SimulationJob>& jobs, int rank,
                                       std::stop_token stop) override;
    std::string describe() const override;
    int slotCount() const override { return threads_; }
    SlotUsage usage() const override;
    double cpuSecondsOf(int rank) const override;
    int threads() const { return threads_; }

private:
    struct Batch;
    void work();
    /// The next job to hand out, with its batch; null when none waits. Under mutex_.
    Batch* nextBatch();

    int threads_;
    double born_; ///< when the pool was made (steady clock, seconds)
    mutable std::mutex mutex_;
    std::condition_variable jobsWaiting_;
    bool closing_ = false;
    std::vector<std::unique_ptr<MissionRun>> missions_; ///< each with its arena and lead-in poses, built once
    std::vector<Batch*> waiting_;                       ///< batches with jobs not yet handed out, by rank
    std::uint64_t batches_ = 0;                         ///< batches begun, to order those of one rank
    double busySeconds_ = 0.0;
    std::map<int, double> cpuSeconds_; ///< of each rank's jobs
    std::vector<std::jthread> workers_;
};

} // namespace dtf::core
