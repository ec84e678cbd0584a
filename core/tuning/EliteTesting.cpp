// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/EliteTesting.h"

#include "base/ParallelFor.h"
#include "base/RandomGenerator.h"

#include <algorithm>

namespace dtf::core {

std::vector<int> elitesToTest(const TuningResult& result, int testNbElites, bool testIterationElites) {
    std::vector<int> ids;
    const auto take = [&](const std::vector<int>& elites) {
        for (std::size_t k = 0; k < elites.size() && static_cast<int>(k) < testNbElites; ++k) {
            if (std::find(ids.begin(), ids.end(), elites[k]) == ids.end()) {
                ids.push_back(elites[k]);
            }
        }
    };
    if (testNbElites <= 0) {
        return ids;
    }
    if (testIterationElites) {
        for (const std::vector<int>& elites : result.iterationElites) {
            take(elites);
        }
    } else {
        take(result.elites);
    }
    return ids;
}

EliteTest testElites(const std::vector<int>& ids, const TuningResult& result, int instanceCount,
                     std::uint64_t seed, int threads, const TargetFunction& target) {
    EliteTest t;
    t.configurations = ids;
    // Its own stream: the test's seeds do not depend on how far the race's generator went.
    base::RandomGenerator rng(seed ^ 0x7465737473656564ULL);
    for (int i = 0; i < instanceCount; ++i) {
        t.instanceIds.push_back(std::to_string(i + 1) + "t");
        t.seeds.push_back(static_cast<std::uint64_t>(rng.uniformInt(1, 2147483647)));
    }
    t.costs.assign(static_cast<std::size_t>(instanceCount), std::vector<double>(ids.size()));
    const std::size_t n = ids.size();
    base::parallelFor(static_cast<std::size_t>(instanceCount) * n, threads, [&](std::size_t k) {
        const std::size_t i = k / n, c = k % n;
        const int id = ids[c];
        t.costs[i][c] = target(result.configurations[static_cast<std::size_t>(id - 1)], id,
                               static_cast<int>(i), t.seeds[i]);
    });
    return t;
}

} // namespace dtf::core
