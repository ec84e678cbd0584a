// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The tuner's own cost per experiment run: Iterated F-race on the peer space of
// docs/iterated-frace.md with an in-process target of the peer formula, whose own time is measured and
// subtracted, so what remains is sampling, racing, tests and bookkeeping; with and without the experiment
// log. bench/tuning/run.sh measures irace the same way on this machine (bench/irace/own-time.R) and
// passes its figure as --irace-us, for the verdict against the target: under 1 % of irace's own work.
//
//   dtf_bench_tuning [--runs N] [--budget B] [--parameters FILE] [--irace-us US]
#include "base/Median.h"
#include "core/tuning/IteratedRace.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

using namespace dtf::core;
using dtf::base::median;

namespace {
double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// The peer target's formula (docs/iterated-frace.md, "The peer scenario") with noise from the seed.
double peerCost(const TuningSpace& s, const Configuration& c, int instance, std::uint64_t seed) {
    const auto num = [&](const char* n) {
        const Value& v = c[static_cast<std::size_t>(s.indexOf(n))];
        return v.isNa() ? 0.0 : v.number;
    };
    const auto text = [&](const char* n) { return c[static_cast<std::size_t>(s.indexOf(n))].text; };
    const double k = instance + 1;
    double cost = std::pow(num("att") - 3.2, 2) + 2 * std::pow(num("alpha") - 0.3 - 0.02 * k, 2) +
                  0.5 * std::abs(num("nstates") - 3);
    cost += text("mode") == "low" ? 0.4 : (text("mode") == "high" ? 0.2 : 0.0);
    const std::string a = text("algo");
    cost += a == "exploration" ? 0.1 + std::pow((num("rwm") - 42) / 50, 2) : (a == "attraction" ? 0.6 : 0.9);
    dtf::base::RandomGenerator noise(seed);
    return cost + 0.05 * k + 0.15 * noise.normal();
}
} // namespace

int main(int argc, char** argv) {
    int runs = 5;
    long long budget = 2000;
    std::string parameters = std::string(DTF_SOURCE_DIR) + "/bench/irace/parameters.txt";
    double iraceMicroseconds = 0; // irace's own time per experiment on this machine; 0 when not measured
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::strcmp(argv[i], "--runs") == 0) {
            runs = std::max(1, std::atoi(argv[i + 1]));
        } else if (std::strcmp(argv[i], "--budget") == 0) {
            budget = std::atoll(argv[i + 1]);
        } else if (std::strcmp(argv[i], "--parameters") == 0) {
            parameters = argv[i + 1];
        } else if (std::strcmp(argv[i], "--irace-us") == 0) {
            iraceMicroseconds = std::atof(argv[i + 1]);
        }
    }
    const TuningSpace space = TuningSpace::load(parameters);
    std::printf(
        "# DTF tuner benchmark: Iterated F-race on %s (d = %d), budget %lld, in-process peer target,\n",
        std::filesystem::path(parameters).filename().c_str(), space.freeCount(), budget);
    std::printf("# its own time subtracted; one thread, %d runs (seeds 1..%d), medians; process CPU time per "
                "experiment run\n\n",
                runs, runs);
    const std::string log = (std::filesystem::temp_directory_path() / "dtf_bench_tuning.log").string();
    std::vector<double> bare, logged, experiments, iterations;
    for (int r = 1; r <= runs; ++r) {
        for (const bool withLog : {false, true}) {
            std::filesystem::remove(log);
            std::filesystem::remove(log + ".checkpoint");
            Scenario sc;
            sc.maxExperiments = budget;
            sc.seed = static_cast<std::uint64_t>(r);
            sc.digits = 4;
            IteratedRace race(space, sc, 10);
            if (withLog) {
                race.setLog(log);
            }
            // The target's own time, read around each call on the steady clock (a read costs tens of ns,
            // where the process CPU clock is a system call); the target runs on this thread, so its wall time
            // is its CPU time. The clock reads themselves stay on the tuner's side.
            double inTarget = 0;
            const double c0 = cpuSeconds();
            const TuningResult result = race.run([&](const Configuration& c, int, int i, std::uint64_t seed) {
                const auto t0 = std::chrono::steady_clock::now();
                const double cost = peerCost(space, c, i, seed);
                inTarget += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                return cost;
            });
            const double perExperiment = (cpuSeconds() - c0 - inTarget) / static_cast<double>(result.used);
            (withLog ? logged : bare).push_back(perExperiment);
            if (!withLog) {
                experiments.push_back(static_cast<double>(result.used));
                iterations.push_back(result.iterations);
            }
        }
    }
    std::filesystem::remove(log);
    std::filesystem::remove(log + ".checkpoint");
    std::printf("experiments used        : %.0f of %lld (median), %.0f iterations\n", median(experiments),
                budget, median(iterations));
    std::printf(
        "tuner CPU per experiment: %8.2f us without a log, %8.2f us with the experiment log and checkpoint\n",
        1e6 * median(bare), 1e6 * median(logged));
    if (iraceMicroseconds > 0) {
        const double share = 100.0 * median(logged) / (1e-6 * iraceMicroseconds);
        std::printf(
            "irace 3.5, same target  : %8.1f us per experiment on this machine (bench/irace/own-time.R)\n",
            iraceMicroseconds);
        std::printf("target: dtf with its log under 1 %% of irace's own time per experiment: %s (%.2f %%)\n",
                    share < 1.0 ? "met" : "NOT met", share);
    } else {
        std::printf("target: dtf with its log under 1 %% of irace's own time per experiment: not measured "
                    "(no --irace-us; bash bench/tuning/run.sh measures irace on this machine)\n");
    }
    return 0;
}
