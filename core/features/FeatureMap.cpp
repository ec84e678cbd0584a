// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/features/FeatureMap.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace dtf::core {

double FeatureMap::transform(double distance) {
    return std::pow(10.0, -2.0 * distance / kArenaWidth);
}

std::vector<double> FeatureMap::of(std::span<const sim::Vec2> robots,
                                   std::span<const sim::FloorPatch> patches) {
    const std::size_t n = robots.size();
    std::vector<double> phi;
    phi.reserve((patches.size() + 1) * n);
    std::vector<double> block(n);
    const auto append = [&] {
        std::sort(block.begin(), block.end(), std::greater<>());
        phi.insert(phi.end(), block.begin(), block.end());
    };
    for (const sim::FloorPatch& patch : patches) {
        for (std::size_t i = 0; i < n; ++i) {
            block[i] = transform(patch.distance(robots[i]));
        }
        append();
    }
    for (std::size_t i = 0; i < n; ++i) {
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < n; ++j) {
            if (j != i) {
                nearest = std::min(nearest, (robots[j] - robots[i]).length());
            }
        }
        block[i] = n > 1 ? transform(nearest) : 0.0;
    }
    append();
    return phi;
}

std::vector<std::string> FeatureMap::labels(std::span<const sim::FloorPatch> patches, int robots) {
    std::vector<std::string> out;
    for (std::size_t k = 0; k <= patches.size(); ++k) {
        const std::string base =
            k < patches.size()
                ? (patches[k].name().empty() ? "patch " + std::to_string(k) : patches[k].name())
                : "nearest peer";
        for (int i = 1; i <= robots; ++i) {
            out.push_back(base + " " + std::to_string(i));
        }
    }
    return out;
}

double featureDistance(std::span<const double> a, std::span<const double> b) {
    if (a.size() != b.size()) {
        throw std::invalid_argument("feature vectors of different lengths");
    }
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return std::sqrt(sum);
}

} // namespace dtf::core
