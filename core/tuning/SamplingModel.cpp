// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/SamplingModel.h"

#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dtf::core {

namespace {
using Type = TuningParameter::Type;

/// A draw of N(mean, sigma) truncated to [lo, hi], by inversion of the normal distribution.
double truncatedNormal(base::RandomGenerator& rng, double mean, double sigma, double lo, double hi) {
    if (!(sigma > 0.0) || lo >= hi) {
        return std::clamp(mean, lo, hi);
    }
    const boost::math::normal n(mean, sigma);
    const double a = boost::math::cdf(n, lo), b = boost::math::cdf(n, hi);
    if (!(b > a)) { // the interval lies far in a tail: the nearest end
        return mean < lo ? lo : hi;
    }
    const double u = a + (b - a) * rng.uniform();
    const double x = boost::math::quantile(n, std::clamp(u, 1e-300, 1.0 - 1e-16));
    return std::clamp(x, lo, hi);
}
} // namespace

double roundTo(double x, int digits) {
    const double scale = std::pow(10.0, digits);
    return std::nearbyint(x * scale) / scale;
}

Configuration sampleUniform(const TuningSpace& space, base::RandomGenerator& rng, int digits) {
    const auto& ps = space.parameters();
    Configuration c(ps.size(), Value::na());
    for (int i : space.order()) {
        const TuningParameter& p = ps[static_cast<std::size_t>(i)];
        if (!space.isActive(i, c)) {
            continue;
        }
        if (!p.isNumeric()) {
            c[static_cast<std::size_t>(i)] = Value::of(p.values[static_cast<std::size_t>(
                rng.uniformInt(0, static_cast<std::int64_t>(p.values.size()) - 1))]);
            continue;
        }
        const double lo = space.lowerBound(i, c), hi = space.upperBound(i, c);
        double v = 0.0;
        if (p.type == Type::Integer) {
            if (p.logScale) {
                v = std::floor(std::exp(rng.uniform(std::log(lo), std::log(hi + 1.0))));
            } else {
                v = std::floor(rng.uniform(lo, hi + 1.0));
            }
            v = std::min(v, hi);
        } else {
            v = p.logScale ? std::exp(rng.uniform(std::log(lo), std::log(hi))) : rng.uniform(lo, hi);
            v = std::clamp(roundTo(v, digits), lo, hi);
        }
        c[static_cast<std::size_t>(i)] = Value::of(v);
    }
    return c;
}

SamplingModel SamplingModel::initial(const TuningSpace& space) {
    const auto& ps = space.parameters();
    SamplingModel m;
    m.probabilities.resize(ps.size());
    m.sigma.assign(ps.size(), 0.0);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const TuningParameter& p = ps[i];
        if (p.type == Type::Categorical) {
            m.probabilities[i].assign(p.values.size(), 1.0 / static_cast<double>(p.values.size()));
        } else if (p.type == Type::Ordinal) {
            m.sigma[i] = (static_cast<double>(p.values.size()) - 1.0) / 2.0;
        } else if (p.logScale || !p.lower.names().empty() || !p.upper.names().empty()) {
            m.sigma[i] = 0.5; // a fraction of the (log or dependent) range
        } else {
            m.sigma[i] = (p.upper.evaluateWith({}).number - p.lower.evaluateWith({}).number) / 2.0;
        }
    }
    m.sigmaInitial = m.sigma;
    return m;
}

void SamplingModel::updateProbabilities(std::vector<double>& prob, std::size_t chosen, int j, int iterations,
                                        int freeParameters, bool elitist) {
    const double w = (j - 1.0) / iterations;
    for (double& v : prob) {
        v *= 1.0 - w;
    }
    prob[chosen] += w;
    double sum = std::accumulate(prob.begin(), prob.end(), 0.0);
    for (double& v : prob) {
        v /= sum;
    }
    if (elitist) { // cap at 0.2^(1/d), then normalise again
        const double cap = std::pow(0.2, 1.0 / freeParameters);
        for (double& v : prob) {
            v = std::min(v, cap);
        }
        sum = std::accumulate(prob.begin(), prob.end(), 0.0);
        for (double& v : prob) {
            v /= sum;
        }
    }
}

double SamplingModel::shrunkSigma(double sigma, int newCount, int freeParameters) {
    return sigma * std::pow(1.0 / std::max(1, newCount), 1.0 / freeParameters);
}

void SamplingModel::widen(int newCount, int freeParameters) {
    const double d = freeParameters;
    for (std::size_t i = 0; i < probabilities.size(); ++i) {
        auto& prob = probabilities[i];
        if (!prob.empty()) {
            const double top = *std::max_element(prob.begin(), prob.end());
            double sum = 0.0;
            for (double& v : prob) {
                v = 0.9 * v + 0.1 * top;
                sum += v;
            }
            for (double& v : prob) {
                v /= sum;
            }
        } else {
            sigma[i] = std::min(sigma[i] * std::pow(newCount, 2.0 / d),
                                sigmaInitial[i] * std::pow(1.0 / newCount, 1.0 / d));
        }
    }
}

Configuration SamplingModel::sampleAround(const TuningSpace& space, const Configuration& parent,
                                          base::RandomGenerator& rng, int digits) const {
    const auto& ps = space.parameters();
    Configuration c(ps.size(), Value::na());
    for (int i : space.order()) {
        const auto k = static_cast<std::size_t>(i);
        const TuningParameter& p = ps[k];
        if (!space.isActive(i, c)) {
            continue;
        }
        if (p.type == Type::Categorical) {
            const auto& prob = probabilities[k];
            double u = rng.uniform(), acc = 0.0;
            std::size_t pick = prob.size() - 1;
            for (std::size_t v = 0; v < prob.size(); ++v) {
                acc += prob[v];
                if (u < acc) {
                    pick = v;
                    break;
                }
            }
            c[k] = Value::of(p.values[pick]);
            continue;
        }
        if (p.type == Type::Ordinal) {
            const double levels = static_cast<double>(p.values.size());
            double index = 0.0;
            if (parent[k].isNa()) {
                index = std::floor(rng.uniform(0.0, levels));
            } else {
                const double at = static_cast<double>(
                    std::find(p.values.begin(), p.values.end(), parent[k].text) - p.values.begin());
                index = std::floor(truncatedNormal(rng, at + 0.5, sigma[k], 0.0, levels));
            }
            c[k] = Value::of(p.values[static_cast<std::size_t>(std::min(index, levels - 1.0))]);
            continue;
        }
        const double lo = space.lowerBound(i, c), hi = space.upperBound(i, c);
        const bool relative = p.logScale || !p.lower.names().empty() || !p.upper.names().empty();
        const bool usable = !parent[k].isNa() && parent[k].number >= lo && parent[k].number <= hi;
        double v = 0.0;
        if (!usable) { // no usable parent value: uniform, as for iteration 1
            if (p.type == Type::Integer) {
                v = std::min(std::floor(rng.uniform(lo, hi + 1.0)), hi);
            } else {
                v = roundTo(rng.uniform(lo, hi), digits);
            }
        } else if (p.logScale) {
            const double top = p.type == Type::Integer ? hi + 1.0 : hi;
            const double a = std::log(lo), b = std::log(top);
            const double x =
                (std::log(parent[k].number + (p.type == Type::Integer ? 0.5 : 0.0)) - a) / (b - a);
            v = std::exp(a + (b - a) * truncatedNormal(rng, x, sigma[k], 0.0, 1.0));
            v = p.type == Type::Integer ? std::min(std::floor(v), hi) : roundTo(v, digits);
        } else if (p.type == Type::Integer) {
            const double s = relative ? sigma[k] * (hi + 1.0 - lo) : sigma[k];
            v = std::min(std::floor(truncatedNormal(rng, parent[k].number + 0.5, s, lo, hi + 1.0)), hi);
        } else {
            const double s = relative ? sigma[k] * (hi - lo) : sigma[k];
            v = roundTo(truncatedNormal(rng, parent[k].number, s, lo, hi), digits);
        }
        c[k] = Value::of(std::clamp(v, lo, hi));
    }
    return c;
}

bool similarConfigurations(const TuningSpace& space, const Configuration& a, const Configuration& b,
                           double threshold) {
    const auto& ps = space.parameters();
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (a[i].isNa() != b[i].isNa()) {
            return false;
        }
        if (a[i].isNa()) {
            continue;
        }
        if (!ps[i].isNumeric()) {
            if (a[i].text != b[i].text) {
                return false;
            }
            continue;
        }
        const double range =
            space.upperBound(static_cast<int>(i), a) - space.lowerBound(static_cast<int>(i), a);
        if (std::abs(a[i].number - b[i].number) > threshold * (range > 0.0 ? range : 1.0)) {
            return false;
        }
    }
    return true;
}

} // namespace dtf::core
