// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/DesignSeeds.h"

#include "core/evaluation/Evaluation.h"

namespace dtf::core {

namespace {
constexpr int kInitialStream = 1000;  // + loop
constexpr int kRaceStream = 2000;     // + 100 loop + iteration
constexpr int kEstimateStream = 3000; // + loop
constexpr int kScoreStream = 4000;
} // namespace

std::uint64_t DesignSeeds::initial(std::uint64_t seed, int loop) {
    return runSeed(seed, kInitialStream + loop);
}

std::uint64_t DesignSeeds::race(std::uint64_t seed, int loop, int iteration) {
    return runSeed(seed, kRaceStream + 100 * loop + iteration);
}

std::uint64_t DesignSeeds::estimate(std::uint64_t seed, int loop) {
    return runSeed(seed, kEstimateStream + loop);
}

std::uint64_t DesignSeeds::score(std::uint64_t seed) {
    return runSeed(seed, kScoreStream);
}

} // namespace dtf::core
