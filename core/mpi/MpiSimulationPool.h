// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/evaluation/SimulationPool.h"

#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace dtf::core {

/// The MPI job this process is part of. MPI is started only when the process was launched by mpirun
/// (or srun), so the same `dtf` runs alone without it.
class MpiSession {
public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    bool active() const { return active_; }
    int rank() const { return rank_; }
    int size() const { return size_; }

    /// What a rank other than 0 does: simulate the jobs rank 0 sends until it says stop. Returns the
    /// process's exit status: 2 when rank 0 runs another build (it is told so, MpiMessage).
    int serve();

private:
    bool active_ = false;
    int rank_ = 0;
    int size_ = 1;
};

/// Rank 0's pool: hands the jobs out to the worker ranks (ranks 1 ... N-1) a few at a time, each to the
/// first rank that is free, and puts the results back in job order, so that a design is identical to a
/// local one with the same seed. Each worker simulates on `threadsPerRank` threads (0: its cores). What
/// the ranks send each other is MpiMessage's: the constructor greets every worker and throws MpiMessageError
/// (after telling them all to stop) when one runs another build.
///
/// One thread of rank 0 (the dispatcher) makes every MPI call once the greeting is done, so any number of
/// designs may call run() at once from their own threads: their jobs queue by rank (runRanked) and a chunk
/// may mix batches. Callers serialise their jobs (MpiMessage::job), queue them and wait for their results,
/// so that the dispatcher, the one thread that bounds the pool's throughput on many ranks, only joins
/// texts and makes MPI calls.
///
/// A rank that dies ends the whole MPI job (mpirun names it); the run folder's checkpoint then resumes
/// with or without MPI. After any error (a rank's, an interruption) the pool refuses further work and every
/// batch waiting fails with that error: chunks may still be out, and their results must not be taken for
/// a later batch's.
class MpiSimulationPool final : public SimulationPool {
public:
    MpiSimulationPool(const MpiSession& session, int threadsPerRank);
    ~MpiSimulationPool() override; ///< tells the workers to stop
    MpiSimulationPool(const MpiSimulationPool&) = delete;
    MpiSimulationPool& operator=(const MpiSimulationPool&) = delete;

    int addMission(const Mission& mission) override;
    /// The batch runs to its end whatever `stop` says (its chunks are out on the ranks): under MPI a cancel
    /// takes effect at the next race step.
    std::vector<RunFeatures> run(const std::vector<SimulationJob>& jobs, std::stop_token stop = {}) override;
    std::vector<RunFeatures> runRanked(const std::vector<SimulationJob>& jobs, int rank,
                                       std::stop_token stop) override;
    std::string describe() const override;
    int slotCount() const override { return workers_ * threadsPerRank_; }
    /// From the worker ranks' own measure of their simulations.
    SlotUsage usage() const override;
    double cpuSecondsOf(int rank) const override;

    /// Checked while waiting for results: when it returns true, the batches waiting fail with a
    /// std::runtime_error naming the ranks results were due from (mpirun signals rank 0 when a rank dies).
    void setInterruption(std::function<bool()> f);

    /// Rank 0's dispatcher's own time spent sending jobs and receiving and reading results, in seconds (the
    /// jobs are serialised beforehand, on the threads that queue them), and the jobs run.
    double overheadSeconds() const;
    /// The worker ranks' time outside their simulations (receive, unpack, pack results), in seconds.
    double workerOverheadSeconds() const;
    long long jobsRun() const;

private:
    struct Batch;
    struct Chunk;
    void dispatch();
    /// Takes up to `count` jobs off the waiting batches, lowest rank first. Under mutex_.
    std::vector<std::pair<std::size_t, const std::string*>> takeJobs(std::size_t count);
    /// Fails every open batch with `why` and takes no more work. Under mutex_.
    void breakDown(const std::string& why);
    void refuseWhenBroken() const; ///< under mutex_

    int workers_;
    int threadsPerRank_;
    double born_;
    mutable std::mutex mutex_;
    std::condition_variable wake_; ///< the dispatcher, when work or the end comes
    bool closing_ = false;
    std::string broken_;                    ///< the first error, once there was one
    std::vector<std::string> missionTexts_; ///< missions added, not yet sent
    int missions_ = 0;
    std::vector<Batch*> waiting_; ///< batches with jobs not yet sent, by rank then age
    std::vector<Batch*> open_;    ///< batches whose results are not all in
    std::uint64_t batches_ = 0;
    std::size_t numbered_ = 0;                                  ///< jobs sent so far
    std::map<std::size_t, std::pair<Batch*, std::size_t>> out_; ///< sent jobs: batch and place in it
    double overhead_ = 0.0;
    double workerOverhead_ = 0.0;
    double simulating_ = 0.0;
    std::map<int, double> cpuSeconds_;
    long long jobs_ = 0;
    std::function<bool()> interrupted_;
    std::thread dispatcher_;
};

} // namespace dtf::core
