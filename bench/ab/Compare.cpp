// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The comparison of scripts/ab-simulator.sh: simulations of the two simulator trees alternate in one
// process, so a slow spell of this shared machine weighs on both alike; the paired ratio B / A is the
// figure to read (runs only: a Simulation's set-up is not timed). Then every step of three seeds is hashed
// on both sides (poses and RM3 outputs): "identical" means the two trees gave these runs to the last bit.
//
// With a design workload (bench/workload/design-workload.json) the experiments are those of real designs
// instead of the random-walk test runs: each experiment once on each side, alternating, then the first
// ten hashed on both.
//
//   ab-compare [SIMULATIONS]
//   ab-compare --workload FILE
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <vector>

namespace dtfA {
double runSimulation(std::uint64_t seed, std::uint64_t* hash);
int workloadSize(const char* path);
double runWorkload(const char* path, int index, std::uint64_t* hash);
void profileWorkload(const char* path, int index, double* parts);
} // namespace dtfA
namespace dtfB {
double runSimulation(std::uint64_t seed, std::uint64_t* hash);
int workloadSize(const char* path);
double runWorkload(const char* path, int index, std::uint64_t* hash);
void profileWorkload(const char* path, int index, double* parts);
} // namespace dtfB

namespace {
double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}
} // namespace

int compareWorkload(const char* path) {
    const int n = dtfB::workloadSize(path);
    if (dtfA::workloadSize(path) != n || n == 0) {
        std::fprintf(stderr, "ab-compare: %s: the two sides read different workloads\n", path);
        return 2;
    }
    std::vector<double> a, b, ratio;
    for (int i = 0; i < n; ++i) {
        const bool aFirst = i % 2 != 0;
        const double first =
            aFirst ? dtfA::runWorkload(path, i, nullptr) : dtfB::runWorkload(path, i, nullptr);
        const double second =
            aFirst ? dtfB::runWorkload(path, i, nullptr) : dtfA::runWorkload(path, i, nullptr);
        a.push_back(aFirst ? first : second);
        b.push_back(aFirst ? second : first);
        ratio.push_back(b.back() / a.back());
    }
    std::uint64_t ha = 0xcbf29ce484222325ull, hb = ha;
    for (int i = 0; i < std::min(n, 10); ++i) {
        dtfA::runWorkload(path, i, &ha);
        dtfB::runWorkload(path, i, &hb);
    }
    const double sa = std::accumulate(a.begin(), a.end(), 0.0), sb = std::accumulate(b.begin(), b.end(), 0.0);
    std::printf("design workload: %d experiments of real designs (%s)\n", n, path);
    std::printf("A (base)          : %6.2f ms cpu per experiment (mean; median %.2f)\n", 1e3 * sa / n,
                1e3 * quantile(a, 0.5));
    std::printf("B (working tree)  : %6.2f ms cpu per experiment (mean; median %.2f)\n", 1e3 * sb / n,
                1e3 * quantile(b, 0.5));
    std::printf("B / A, total CPU  : %6.3f\n", sb / sa);
    std::printf("B / A, paired     : %6.3f  (quartiles %.3f .. %.3f)\n", quantile(ratio, 0.5),
                quantile(ratio, 0.25), quantile(ratio, 0.75));
    std::printf("runs (first 10 experiments, every step's poses and RM3 outputs): %s\n",
                ha == hb ? "identical" : "DIFFERENT");
    // The split per part of the step, each side's every experiment profiled once (the profile's clock
    // reads add to the parts: compare the sides, not these with the unprofiled means above).
    double pa[8] = {}, pb[8] = {};
    for (int i = 0; i < n; ++i) {
        dtfA::profileWorkload(path, i, pa);
        dtfB::profileWorkload(path, i, pb);
    }
    const char* names[] = {"physics",           "neighbours", "proximity", "ground",
                           "range-and-bearing", "camera",     "RM3",       "control"};
    std::printf("\nsplit, ms per 120 s of simulated time (profiled)   A        B    B / A\n");
    for (int k = 0; k < 8; ++k) {
        std::printf("  %-18s %28.2f %8.2f %8.3f\n", names[k], 1e3 * pa[k] / n, 1e3 * pb[k] / n,
                    pb[k] / pa[k]);
    }
    return 0;
}

int main(int argc, char** argv) {
    if (argc > 2 && std::strcmp(argv[1], "--workload") == 0) {
        return compareWorkload(argv[2]);
    }
    const int n = argc > 1 ? std::max(4, std::atoi(argv[1])) : 40;
    std::vector<double> a, b, ratio;
    for (int i = 0; i < n; ++i) {
        const auto seed = static_cast<std::uint64_t>(100 + i % 10);
        // Alternate which goes first, so neither always runs on a warm cache.
        const double first = i % 2 ? dtfA::runSimulation(seed, nullptr) : dtfB::runSimulation(seed, nullptr);
        const double second = i % 2 ? dtfB::runSimulation(seed, nullptr) : dtfA::runSimulation(seed, nullptr);
        const double ta = i % 2 ? first : second, tb = i % 2 ? second : first;
        a.push_back(ta);
        b.push_back(tb);
        ratio.push_back(tb / ta);
    }
    std::uint64_t ha = 0xcbf29ce484222325ull, hb = ha;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        dtfA::runSimulation(seed, &ha);
        dtfB::runSimulation(seed, &hb);
    }
    std::printf("A (base)          : %6.2f ms cpu per simulation (median of %d; min %.2f)\n",
                1e3 * quantile(a, 0.5), n, 1e3 * quantile(a, 0.0));
    std::printf("B (working tree)  : %6.2f ms cpu per simulation (median of %d; min %.2f)\n",
                1e3 * quantile(b, 0.5), n, 1e3 * quantile(b, 0.0));
    std::printf("B / A, paired     : %6.3f  (quartiles %.3f .. %.3f)\n", quantile(ratio, 0.5),
                quantile(ratio, 0.25), quantile(ratio, 0.75));
    std::printf("runs (3 seeds, every step's poses and RM3 outputs): %s\n",
                ha == hb ? "identical" : "DIFFERENT");
    return ha == hb ? 0 : 1;
}
