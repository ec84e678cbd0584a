// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The MPI back end's cost. Alone: the throughput of mission AB's simulations (the manual
// baseline, 120 s each) on 1 and 2 local threads. Under `mpirun -np N`: rank 0 first runs the same jobs
// on N - 1 local threads, then hands them to the N - 1 worker ranks (1 thread each), in the same run, so
// the two share the machine's state; it prints both throughputs, their ratio, and rank 0's own time per
// experiment in MPI calls and (de)serialisation.
//
//   dtf_bench_mpi [--jobs N]          mpirun -np 3 --oversubscribe dtf_bench_mpi [--jobs N]
#include "core/design/ManualBaseline.h"
#include "core/mission/MissionFile.h"
#include "core/mpi/MpiSimulationPool.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>

using namespace dtf;

namespace {
struct Timing {
    double wall = 0.0;
    double cpu = 0.0; ///< this process's, all threads
};

double processCpu() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Timing timed(core::SimulationPool& pool, int mission, const std::vector<core::SimulationJob>& jobs) {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = processCpu();
    (void)mission;
    pool.run(jobs);
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count(), processCpu() - c0};
}
} // namespace

int main(int argc, char** argv) {
    core::MpiSession session(argc, argv);
    if (session.active() && session.rank() > 0) {
        return session.serve();
    }
    int count = 120;
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::strcmp(argv[i], "--jobs") == 0) {
            count = std::atoi(argv[i + 1]);
        }
    }
    const std::string missions = DTF_SOURCE_DIR "/missions";
    const core::Mission mission = core::MissionFile::load(missions + "/AB.json");
    const core::ControllerDescription controller = core::manualBaseline(mission, missions + "/baseline");
    std::vector<core::SimulationJob> jobs;
    for (int k = 0; k < count; ++k) {
        jobs.push_back({0, controller, static_cast<std::uint64_t>(k + 1)});
    }
    const auto line = [&](const char* what, const Timing& t) {
        std::printf("%-34s: %6.1f simulations/s (wall %6.2f s, rank-0 cpu %6.2f s)\n", what, count / t.wall,
                    t.wall, t.cpu);
    };
    std::printf("# %d simulations of mission AB (manual baseline, 120 s, 20 robots)\n", count);
    if (!session.active() || session.size() == 1) {
        for (const int threads : {1, 2}) {
            core::LocalSimulationPool local(threads);
            const int m = local.addMission(mission);
            line((std::to_string(threads) + " local thread" + (threads == 1 ? "" : "s")).c_str(),
                 timed(local, m, jobs));
        }
        return 0;
    }
    const int workers = session.size() - 1;
    core::LocalSimulationPool local(workers);
    const Timing here = timed(local, local.addMission(mission), jobs);
    line((std::to_string(workers) + " local thread" + (workers == 1 ? "" : "s") + " (same run)").c_str(),
         here);
    Timing there;
    double overhead = 0.0, workerOverhead = 0.0;
    {
        core::MpiSimulationPool pool(session, 1);
        const int m = pool.addMission(mission);
        // Warm-up: OpenMPI opens its connections on first use.
        pool.run(std::vector<core::SimulationJob>(jobs.begin(), jobs.begin() + std::min(count, 2 * workers)));
        const double before = pool.overheadSeconds(), workerBefore = pool.workerOverheadSeconds();
        const long long done = pool.jobsRun();
        there = timed(pool, m, jobs);
        overhead = (pool.overheadSeconds() - before) / static_cast<double>(pool.jobsRun() - done);
        workerOverhead =
            (pool.workerOverheadSeconds() - workerBefore) / static_cast<double>(pool.jobsRun() - done);
    }
    line((std::to_string(session.size()) + " MPI ranks (" + std::to_string(workers) + " worker" +
          (workers == 1 ? "" : "s") + " x 1 thread)")
             .c_str(),
         there);
    const double slower = 100.0 * (there.wall / here.wall - 1.0);
    std::printf("MPI / local wall time per simulation: %.4f  (%+.2f %%)\n", there.wall / here.wall, slower);
    std::printf("target: MPI wall time per simulation under +2 %% of local threads': %s (%+.2f %%)\n",
                slower < 2.0 ? "met" : "NOT met", slower);
    const double simulation = here.wall * workers / count;
    const double work = 100.0 * (overhead + workerOverhead) / simulation;
    std::printf(
        "MPI work per experiment            : rank 0 %.1f us (send, receive, read results) + worker %.1f us "
        "(receive, unpack, pack results) = %.3f %% of a simulation's %.1f ms\n",
        1e6 * overhead, 1e6 * workerOverhead, work, 1e3 * simulation);
    std::printf("target: MPI work per experiment under 2 %% of a simulation: %s (%.3f %%)\n",
                work < 2.0 ? "met" : "NOT met", work);
    return 0;
}
