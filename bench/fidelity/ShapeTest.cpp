// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ShapeTest.h"

#include "base/RandomGenerator.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace dtf::bench {

namespace {

struct Value {
    double x;
    int run; // index into the flattened runs
};

/// D of the labelling: runs with isReference[r] on one side, the rest on the other, over the values
/// sorted once.
double distanceOf(const std::vector<Value>& sorted, const std::vector<char>& isReference,
                  const std::vector<int>& runSize) {
    double na = 0.0, nb = 0.0;
    for (std::size_t r = 0; r < runSize.size(); ++r) {
        (isReference[r] ? na : nb) += runSize[r];
    }
    double ca = 0.0, cb = 0.0, d = 0.0;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        (isReference[static_cast<std::size_t>(sorted[i].run)] ? ca : cb) += 1.0;
        if (i + 1 == sorted.size() || sorted[i + 1].x != sorted[i].x) {
            d = std::max(d, std::abs(ca / na - cb / nb));
        }
    }
    return d;
}

} // namespace

double kolmogorovSmirnovDistance(std::vector<double> a, std::vector<double> b) {
    if (a.empty() || b.empty()) {
        throw std::invalid_argument("kolmogorovSmirnovDistance: a sample is empty");
    }
    std::vector<Value> all;
    for (double x : a) {
        all.push_back({x, 0});
    }
    for (double x : b) {
        all.push_back({x, 1});
    }
    std::sort(all.begin(), all.end(), [](const Value& l, const Value& r) { return l.x < r.x; });
    return distanceOf(all, {1, 0}, {static_cast<int>(a.size()), static_cast<int>(b.size())});
}

ShapeTestResult stratifiedShapeTest(const std::vector<Stratum>& strata, int permutations,
                                    std::uint64_t seed) {
    std::vector<Value> values;
    std::vector<int> runSize;
    std::vector<char> isReference;
    std::vector<std::vector<int>> runsOf; // per stratum, its runs' indices
    std::vector<int> referenceCount;
    for (const Stratum& s : strata) {
        std::vector<int> runs;
        const auto add = [&](const std::vector<double>& run, bool reference) {
            const int r = static_cast<int>(runSize.size());
            for (double x : run) {
                values.push_back({x, r});
            }
            runSize.push_back(static_cast<int>(run.size()));
            isReference.push_back(reference);
            runs.push_back(r);
        };
        for (const auto& run : s.reference) {
            add(run, true);
        }
        for (const auto& run : s.ours) {
            add(run, false);
        }
        runsOf.push_back(runs);
        referenceCount.push_back(static_cast<int>(s.reference.size()));
    }
    std::sort(values.begin(), values.end(), [](const Value& l, const Value& r) { return l.x < r.x; });
    ShapeTestResult result;
    result.distance = distanceOf(values, isReference, runSize);
    if (std::count(isReference.begin(), isReference.end(), 1) == 0 ||
        std::count(isReference.begin(), isReference.end(), 0) == 0) {
        throw std::invalid_argument("stratifiedShapeTest: a side has no runs");
    }
    result.permutations = permutations;
    base::RandomGenerator rng(seed);
    int asLarge = 0;
    std::vector<char> labels(isReference.size());
    for (int b = 0; b < permutations; ++b) {
        for (std::size_t s = 0; s < runsOf.size(); ++s) {
            std::vector<int>& runs = runsOf[s];
            rng.shuffle(runs.data(), static_cast<int>(runs.size()));
            for (std::size_t i = 0; i < runs.size(); ++i) {
                labels[static_cast<std::size_t>(runs[i])] = static_cast<int>(i) < referenceCount[s];
            }
        }
        // A relative tolerance, so that a relabelling that gives the same D in other rounding counts.
        asLarge += distanceOf(values, labels, runSize) >= result.distance * (1.0 - 1e-12);
    }
    result.p = (1.0 + asLarge) / (1.0 + permutations);
    return result;
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) {
        throw std::invalid_argument("quantile: no values");
    }
    std::sort(v.begin(), v.end());
    const double h = (static_cast<double>(v.size()) - 1.0) * q;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

} // namespace dtf::bench
