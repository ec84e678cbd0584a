// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
//
// dtf_bench_paired METHOD A B: the designs of METHOD in experiment folder A against those in B, paired by
// mission and design number (the same seed): per mission the median fresh-seed L2 of each and the paired
// Wilcoxon signed-rank test, then the test over all pairs, and what the designs of each side cost
// (DesignCost). For a change that keeps the seeds, e.g. a warm start against the cold designs of the
// same protocol (bench/design/warm-start.sh).
#include "base/Median.h"
#include "core/design/DesignCost.h"
#include "core/experiment/ExperimentProtocol.h"
#include "core/tuning/Statistics.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace dtf::core;

using dtf::base::median;

namespace {
struct Design {
    double l2 = 0.0;
    DesignCost cost;
};

/// mission -> design number -> the design of `method` in experiment folder `out`
std::map<std::string, std::map<long long, Design>> designsOf(const std::string& method,
                                                             const std::string& out) {
    std::map<std::string, std::map<long long, Design>> all;
    const ResultsTable table = ExperimentProtocol::results(out);
    for (const DesignRecord& d : table.designs()) {
        if (methodKey(d.method) == method && d.cost) {
            all[d.mission][d.design] = {d.l2, *d.cost};
        }
    }
    return all;
}
} // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: dtf_bench_paired METHOD A B (experiment folders)\n");
        return 2;
    }
    const std::string method = argv[1];
    const auto a = designsOf(method, argv[2]), b = designsOf(method, argv[3]);
    std::printf("%s: A = %s, B = %s; designs paired by mission and seed; p: paired Wilcoxon signed-rank, "
                "two-sided (of n pairs it cannot go below 2/2^n: 0.0625 with 5, 0.0313 with 6)\n",
                method.c_str(), argv[2], argv[3]);
    std::printf("%-8s %5s %10s %10s %8s\n", "mission", "pairs", "median A", "median B", "p");
    std::vector<double> allA, allB;
    std::vector<double> costA, costB, expA, expB;
    int lower = 0, missions = 0;
    for (const auto& [mission, byDesign] : b) {
        const auto in = a.find(mission);
        if (in == a.end()) {
            continue;
        }
        std::vector<double> x, y;
        for (const auto& [n, design] : byDesign) {
            if (const auto other = in->second.find(n); other != in->second.end()) {
                x.push_back(other->second.l2);
                y.push_back(design.l2);
                costA.push_back(other->second.cost.simulatedSeconds());
                costB.push_back(design.cost.simulatedSeconds());
                expA.push_back(static_cast<double>(other->second.cost.experiments));
                expB.push_back(static_cast<double>(design.cost.experiments));
            }
        }
        if (x.empty()) {
            continue;
        }
        allA.insert(allA.end(), x.begin(), x.end());
        allB.insert(allB.end(), y.begin(), y.end());
        ++missions;
        lower += median(y) < median(x) ? 1 : 0;
        std::printf("%-8s %5zu %10.3f %10.3f %8.4f\n", mission.c_str(), x.size(), median(x), median(y),
                    wilcoxonPaired(x, y).pValue);
    }
    if (allA.empty()) {
        std::printf("no pairs yet\n");
        return 0;
    }
    const WilcoxonResult all = wilcoxonPaired(allA, allB);
    std::printf("all %zu pairs: median A %.3f, median B %.3f, B - A Hodges-Lehmann %.3f, p %.4f; B's median "
                "lower on %d of %d missions\n",
                allA.size(), median(allA), median(allB), -all.pseudoMedian, all.pValue, lower, missions);
    std::printf("cost per design, median: A %.0f experiments, %.0f simulated s; B %.0f experiments, %.0f "
                "simulated s\n",
                median(expA), median(costA), median(expB), median(costB));
    return 0;
}
