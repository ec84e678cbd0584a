// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

namespace dtf::core {

/// The seeds a design draws from its one seed: separate streams (runSeed(seed, stream)), so that no part of
/// a design depends on how many simulations another part ran, or on the number of threads.
struct DesignSeeds {
    /// The random machine of loop `loop`'s iteration 0.
    static std::uint64_t initial(std::uint64_t seed, int loop);
    /// The race of iteration `iteration` of loop `loop`.
    static std::uint64_t race(std::uint64_t seed, int loop, int iteration);
    /// The evaluation that estimates mu of every machine of loop `loop` (the same runs each iteration:
    /// common random numbers).
    static std::uint64_t estimate(std::uint64_t seed, int loop);
    /// The evaluation on fresh seeds that scores the result.
    static std::uint64_t score(std::uint64_t seed);
};

} // namespace dtf::core
