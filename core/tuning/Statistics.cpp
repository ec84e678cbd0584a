// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/Statistics.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace dtf::core {

std::vector<double> ranks(std::span<const double> values) {
    const std::size_t n = values.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n;) {
        std::size_t j = i;
        while (j + 1 < n && values[order[j + 1]] == values[order[i]]) {
            ++j;
        }
        const double average = 0.5 * static_cast<double>(i + j) + 1.0; // ranks i+1 .. j+1
        for (std::size_t k = i; k <= j; ++k) {
            r[order[k]] = average;
        }
        i = j + 1;
    }
    return r;
}

namespace {
/// Sum over the groups of tied values of t^3 - t.
double tieSum(std::span<const double> values) {
    std::vector<double> v(values.begin(), values.end());
    std::sort(v.begin(), v.end());
    double sum = 0.0;
    for (std::size_t i = 0; i < v.size();) {
        std::size_t j = i;
        while (j + 1 < v.size() && v[j + 1] == v[i]) {
            ++j;
        }
        const double t = static_cast<double>(j - i + 1);
        sum += t * t * t - t;
        i = j + 1;
    }
    return sum;
}
} // namespace

FriedmanResult friedman(const BlockDesign& d, double confidence) {
    const int n = d.rows, k = d.columns;
    if (n < 1 || k < 2 || d.costs.size() != static_cast<std::size_t>(n * k)) {
        throw std::invalid_argument("friedman: needs at least one row and two columns");
    }
    FriedmanResult out;
    out.rankSums.assign(static_cast<std::size_t>(k), 0.0);
    double ties = 0.0, squares = 0.0;
    for (int i = 0; i < n; ++i) {
        const std::span<const double> row(d.costs.data() + static_cast<std::size_t>(i * k),
                                          static_cast<std::size_t>(k));
        const std::vector<double> r = ranks(row);
        for (int j = 0; j < k; ++j) {
            out.rankSums[static_cast<std::size_t>(j)] += r[static_cast<std::size_t>(j)];
            squares += r[static_cast<std::size_t>(j)] * r[static_cast<std::size_t>(j)];
        }
        ties += tieSum(row);
    }
    const double mean = n * (k + 1) / 2.0;
    double spread = 0.0;
    for (double rj : out.rankSums) {
        spread += (rj - mean) * (rj - mean);
    }
    const double denominator = n * k * (k + 1.0) - ties / (k - 1.0);
    out.survivors.resize(static_cast<std::size_t>(k));
    std::iota(out.survivors.begin(), out.survivors.end(), 0);
    if (denominator <= 0.0) { // every row all ties: no information
        out.statistic = std::numeric_limits<double>::quiet_NaN();
        out.pValue = std::numeric_limits<double>::quiet_NaN();
        return out;
    }
    out.statistic = 12.0 * spread / denominator;
    const boost::math::chi_squared chi(k - 1.0);
    out.pValue = boost::math::cdf(boost::math::complement(chi, std::max(0.0, out.statistic)));
    const double alpha = 1.0 - confidence;
    if (!(out.pValue < alpha) || n < 2) {
        return out;
    }
    // Conover (1999), pp. 369-371, as irace: D = t_{1-alpha/2; (n-1)(k-1)} sqrt(2 (n A - sum R_j^2) /
    // ((n-1)(k-1))).
    double sumR2 = 0.0;
    for (double rj : out.rankSums) {
        sumR2 += rj * rj;
    }
    const double dof = (n - 1.0) * (k - 1.0);
    const boost::math::students_t t(dof);
    out.criticalDifference = boost::math::quantile(t, 1.0 - alpha / 2.0) *
                             std::sqrt(std::max(0.0, 2.0 * (n * squares - sumR2) / dof));
    const double best = *std::min_element(out.rankSums.begin(), out.rankSums.end());
    out.survivors.clear();
    for (int j = 0; j < k; ++j) {
        if (std::abs(out.rankSums[static_cast<std::size_t>(j)] - best) <= out.criticalDifference) {
            out.survivors.push_back(j);
        }
    }
    return out;
}

namespace {
/// P(V <= v) for the exact null distribution of the signed-rank statistic with n pairs.
double signedRankCdf(int n, double v) {
    const int maximum = n * (n + 1) / 2;
    std::vector<double> counts(static_cast<std::size_t>(maximum) + 1, 0.0);
    counts[0] = 1.0;
    for (int i = 1; i <= n; ++i) {
        for (int s = maximum; s >= i; --s) {
            counts[static_cast<std::size_t>(s)] += counts[static_cast<std::size_t>(s - i)];
        }
    }
    const double total = std::ldexp(1.0, n);
    double cumulative = 0.0;
    for (int s = 0; s <= maximum && s <= static_cast<int>(std::floor(v + 1e-9)); ++s) {
        cumulative += counts[static_cast<std::size_t>(s)];
    }
    return cumulative / total;
}
/// The signed-rank statistic of differences: V (the sum of the ranks of the positive ones among the
/// magnitudes of the non-zero ones), how many are non-zero, and their ties' t^3 - t sum.
struct SignedRanks {
    double v = 0.0;
    int n = 0;
    double ties = 0.0;
};
SignedRanks signedRanks(std::span<const double> differences) {
    std::vector<double> magnitudes;
    std::vector<bool> positive;
    for (double v : differences) {
        if (v != 0.0) {
            magnitudes.push_back(std::abs(v));
            positive.push_back(v > 0.0);
        }
    }
    SignedRanks out;
    out.n = static_cast<int>(magnitudes.size());
    const std::vector<double> r = ranks(magnitudes);
    for (std::size_t i = 0; i < r.size(); ++i) {
        out.v += positive[i] ? r[i] : 0.0;
    }
    out.ties = tieSum(magnitudes);
    return out;
}

/// The null variance of V for n non-zero differences with the given ties (R's wilcox.test).
double signedRankVariance(int n, double ties) {
    return n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - ties / 48.0;
}

/// Two-sided p of a centred statistic z0 of standard deviation sigma, with R's continuity correction.
double normalTwoSided(double z0, double sigma) {
    if (sigma == 0.0) {
        return 1.0;
    }
    const double correction = z0 > 0.0 ? 0.5 : (z0 < 0.0 ? -0.5 : 0.0);
    const boost::math::normal normal;
    return std::min(
        1.0, 2.0 * boost::math::cdf(boost::math::complement(normal, std::abs((z0 - correction) / sigma))));
}
} // namespace

WilcoxonResult wilcoxonPaired(std::span<const double> x, std::span<const double> y, double confidence) {
    if (x.size() != y.size() || x.empty()) {
        throw std::invalid_argument("wilcoxon: needs two samples of the same, non-zero size");
    }
    std::vector<double> all;
    for (std::size_t i = 0; i < x.size(); ++i) {
        all.push_back(x[i] - y[i]);
    }
    // Hodges-Lehmann: the median of the Walsh averages of all the differences.
    std::vector<double> walsh;
    for (std::size_t i = 0; i < all.size(); ++i) {
        for (std::size_t j = i; j < all.size(); ++j) {
            walsh.push_back(0.5 * (all[i] + all[j]));
        }
    }
    std::sort(walsh.begin(), walsh.end());
    const std::size_t m = walsh.size();
    WilcoxonResult out;
    out.pseudoMedian = m % 2 ? walsh[m / 2] : 0.5 * (walsh[m / 2 - 1] + walsh[m / 2]);

    const SignedRanks sr = signedRanks(all);
    const int n = sr.n;
    if (n == 0) {
        out.pValue = 1.0;
        return out;
    }
    const bool zeros = static_cast<std::size_t>(n) != all.size();
    out.statistic = sr.v;
    const double ties = sr.ties;
    out.exact = n < 50 && ties == 0.0 && !zeros;
    // The interval of the shift: the qu-th smallest and the qu-th largest Walsh average (1-based), qu the
    // lower alpha/2 quantile of the signed-rank distribution (R: qsignrank, at least 1).
    {
        const int pairs = static_cast<int>(all.size());
        const int walshCount = static_cast<int>(m);
        const double alpha = 1.0 - confidence;
        int qu = 0;
        if (out.exact) {
            while (qu < walshCount && signedRankCdf(pairs, qu) < alpha / 2.0) {
                ++qu;
            }
            out.confidence = 1.0 - 2.0 * signedRankCdf(pairs, std::max(qu, 1) - 1.0);
        } else {
            const boost::math::normal normal;
            const double z = boost::math::quantile(boost::math::complement(normal, alpha / 2.0));
            const double sd = std::sqrt(pairs * (pairs + 1.0) * (2.0 * pairs + 1.0) / 24.0);
            qu = static_cast<int>(std::floor(pairs * (pairs + 1) / 4.0 - z * sd));
            out.confidence = confidence;
        }
        qu = std::clamp(qu, 1, walshCount);
        const int ql = walshCount - qu;
        out.shiftLow = walsh[static_cast<std::size_t>(qu - 1)];
        out.shiftHigh = walsh[static_cast<std::size_t>(std::max(ql, qu - 1))];
    }
    if (out.exact) {
        const double v = out.statistic;
        const double p = v > n * (n + 1) / 4.0 ? 1.0 - signedRankCdf(n, v - 1.0) : signedRankCdf(n, v);
        out.pValue = std::min(1.0, 2.0 * p);
        return out;
    }
    // Normal approximation with continuity and tie corrections, as R.
    out.pValue = normalTwoSided(out.statistic - n * (n + 1) / 4.0, std::sqrt(signedRankVariance(n, ties)));
    return out;
}

StratifiedSignedRankResult signedRankStratified(std::span<const std::vector<double>> differences) {
    StratifiedSignedRankResult out;
    double variance = 0.0;
    for (const std::vector<double>& stratum : differences) {
        const SignedRanks sr = signedRanks(stratum);
        out.statistic += sr.v;
        out.expected += sr.n * (sr.n + 1) / 4.0;
        variance += signedRankVariance(sr.n, sr.ties);
        out.pairs += stratum.size();
    }
    out.pValue = normalTwoSided(out.statistic - out.expected, std::sqrt(variance));
    return out;
}

std::vector<double> holmAdjusted(std::span<const double> p) {
    const std::size_t m = p.size();
    std::vector<std::size_t> order(m);
    for (std::size_t i = 0; i < m; ++i) {
        order[i] = i;
    }
    std::stable_sort(order.begin(), order.end(), [&p](std::size_t a, std::size_t b) { return p[a] < p[b]; });
    std::vector<double> out(m);
    double running = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
        running = std::max(running, std::min(1.0, static_cast<double>(m - k) * p[order[k]]));
        out[order[k]] = running;
    }
    return out;
}

} // namespace dtf::core
