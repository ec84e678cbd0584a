// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/evaluation/SimulationPool.h"

#include <functional>
#include <string>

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
/// A rank that dies ends the whole MPI job (mpirun names it); the run folder's checkpoint then resumes
/// with or without MPI. After any error (a rank's, an interruption) the pool refuses further work: chunks
/// of the failed batch may still be out, and their results must not be taken for a later batch's.
class MpiSimulationPool final : public SimulationPool {
public:
    MpiSimulationPool(const MpiSession& session, int threadsPerRank);
    ~MpiSimulationPool() override; ///< tells the workers to stop

    int addMission(const Mission& mission) override;
    /// The batch runs to its end whatever `stop` says (its chunks are out on the ranks): under MPI a cancel
    /// takes effect at the next race step.
    std::vector<RunFeatures> run(const std::vector<SimulationJob>& jobs, std::stop_token stop = {}) override;
    std::string describe() const override;

    /// Checked while waiting for results: when it returns true, run() gives up with a
    /// std::runtime_error naming the ranks it was waiting for (mpirun signals rank 0 when a rank dies).
    void setInterruption(std::function<bool()> f) { interrupted_ = std::move(f); }

    /// Rank 0's own time spent serialising, sending and receiving, in seconds, and the jobs run.
    double overheadSeconds() const { return overhead_; }
    /// The worker ranks' time outside their simulations (receive, unpack, pack results), in seconds.
    double workerOverheadSeconds() const { return workerOverhead_; }
    long long jobsRun() const { return jobs_; }

private:
    std::vector<RunFeatures> runBatch(const std::vector<SimulationJob>& jobs, std::stop_token stop);
    void refuseWhenBroken() const;

    std::string broken_; ///< the first error, once there was one
    int workers_;
    int threadsPerRank_;
    int missions_ = 0;
    double overhead_ = 0.0;
    double workerOverhead_ = 0.0;
    long long jobs_ = 0;
    std::function<bool()> interrupted_;
};

} // namespace dtf::core
