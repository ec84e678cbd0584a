// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/evaluation/SimulationPool.h"

#include <functional>
#include <memory>

namespace dtf::app {

/// The MPI job `dtf` may run in. Launched by `mpirun -np N` (N >= 2), rank 0 runs the command and the
/// other ranks only simulate what it sends them; launched alone, or built without MPI, everything runs
/// on threads and this does nothing.
class Cluster {
public:
    Cluster(int& argc, char**& argv);
    ~Cluster(); ///< rank 0: tells the worker ranks to stop
    Cluster(const Cluster&) = delete;
    Cluster& operator=(const Cluster&) = delete;

    /// A worker rank: main() calls serve() and returns its status instead of running a command.
    bool isWorker() const;
    int serve();

    /// On rank 0 of a job of two ranks or more: the pool of the worker ranks, each simulating on
    /// `threadsPerRank` threads (0: its cores), made on first use. Otherwise null: use threads here.
    core::SimulationPool* pool(int threadsPerRank);
    /// What the pool asks while it waits for workers: when true, it gives up (see MpiSimulationPool).
    void setInterruption(std::function<bool()> f);

    /// The process's cluster (set while main() runs).
    static Cluster* current();

private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace dtf::app
