// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Run under mpirun by tst_cli (mpiPoolSendsSeveralJobsPerMessage): rank 0 runs one batch of many jobs
// over the ranks, with up to MOST jobs per worker thread in a message, and the same batch on a local
// thread. Prints the messages the pool sent; exits 0 only when both gave the same features, job for job.
// (One pool per MPI job: a pool tells the workers to stop when it closes.)
#include "core/control/FsmString.h"
#include "core/mission/MissionFile.h"
#include "core/mpi/MpiSimulationPool.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
    using namespace dtf::core;
    MpiSession session(argc, argv);
    if (!session.active() || session.size() < 2) {
        std::cerr << "run me under mpirun with two ranks or more\n";
        return 2;
    }
    if (session.rank() != 0) {
        return session.serve();
    }
    if (argc < 3) {
        std::cerr << "usage: mpi_pool_chunks MISSION MOST\n";
        return 2;
    }
    const Mission mission = MissionFile::load(argv[1]);
    ControllerDescription walk;
    walk.first = parseFsmString("--nstates 1 --s0 0 --rwm0 5");
    std::vector<SimulationJob> jobs;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        jobs.push_back({0, walk, seed});
    }
    LocalSimulationPool local(1);
    local.addMission(mission);
    const std::vector<RunFeatures> expected = local.run(jobs);
    const int most = std::atoi(argv[2]);
    MpiSimulationPool pool(session, 1, most);
    pool.addMission(mission);
    const bool same = pool.run(jobs) == expected;
    std::cout << "up to " << most << " jobs per thread: " << pool.messagesSent() << " messages for "
              << pool.jobsRun() << " jobs, " << (same ? "the same features" : "OTHER features") << "\n";
    return same ? 0 : 1;
}
