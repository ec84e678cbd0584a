// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>
#include <cstdint>

namespace dtf::base {

__extension__ using UInt128 = unsigned __int128; // GCC/Clang extension, spelled so -Wpedantic accepts it

/// The one source of randomness of a simulation: xoshiro256++ seeded through splitmix64.
///
/// Our own distributions (not <random>'s) so that a seed gives the same run with any standard
/// library; the generator is small, fast and has no global state, so simulations on different
/// threads are independent.
class RandomGenerator {
public:
    explicit RandomGenerator(std::uint64_t seed = 0) { reseed(seed); }

    void reseed(std::uint64_t seed) {
        std::uint64_t z = seed;
        for (auto& word : s_) {
            z += 0x9E3779B97F4A7C15ull;
            std::uint64_t x = z;
            x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
            x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
            word = x ^ (x >> 31);
        }
        hasSpareNormal_ = false;
    }

    /// 64 uniformly random bits.
    std::uint64_t next() {
        const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    /// Uniform in [0, 1).
    // (Conversions go through int64_t: x86 has no direct unsigned 64-bit conversion and the compiler's
    // branchy substitute costs more than the generator.)
    double uniform() { return static_cast<double>(static_cast<std::int64_t>(next() >> 11)) * 0x1.0p-53; }
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

    /// Two independent uniforms in [0, 1) with 32-bit resolution from one draw: for sensor noise, where
    /// 2^-32 is far below anything a sensor resolves and the draws are many.
    void uniformPair(double& a, double& b) {
        const std::uint64_t x = next();
        a = static_cast<double>(static_cast<std::int64_t>(x >> 32)) * 0x1.0p-32;
        b = static_cast<double>(static_cast<std::int64_t>(x & 0xFFFFFFFFu)) * 0x1.0p-32;
    }

    /// Uniform integer in [lo, hi], both included, without modulo bias (Lemire's method).
    std::int64_t uniformInt(std::int64_t lo, std::int64_t hi) {
        const std::uint64_t range = static_cast<std::uint64_t>(hi - lo) + 1u;
        if (range == 0) { // the full 64-bit range
            return static_cast<std::int64_t>(next());
        }
        UInt128 m = static_cast<UInt128>(next()) * range;
        auto low = static_cast<std::uint64_t>(m);
        if (low < range) {
            const std::uint64_t threshold = (0 - range) % range;
            while (low < threshold) {
                m = static_cast<UInt128>(next()) * range;
                low = static_cast<std::uint64_t>(m);
            }
        }
        return lo + static_cast<std::int64_t>(m >> 64);
    }

    /// True with probability p.
    bool bernoulli(double p) { return uniform() < p; }

    /// Standard normal by the polar Box-Muller method (the second value is kept for the next call).
    double normal() {
        if (hasSpareNormal_) {
            hasSpareNormal_ = false;
            return spareNormal_;
        }
        double u, v, s;
        do {
            u = 2.0 * uniform() - 1.0;
            v = 2.0 * uniform() - 1.0;
            s = u * u + v * v;
        } while (s >= 1.0 || s == 0.0);
        const double f = std::sqrt(-2.0 * std::log(s) / s);
        spareNormal_ = v * f;
        hasSpareNormal_ = true;
        return u * f;
    }

    /// Fisher-Yates shuffle of [first, first + n).
    template <typename T>
    void shuffle(T* first, int n) {
        for (int i = n - 1; i > 0; --i) {
            const auto j = static_cast<int>(uniformInt(0, i));
            T tmp = first[i];
            first[i] = first[j];
            first[j] = tmp;
        }
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

    std::uint64_t s_[4]{};
    double spareNormal_ = 0.0;
    bool hasSpareNormal_ = false;
};

} // namespace dtf::base
