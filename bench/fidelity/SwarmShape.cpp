// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "SwarmShape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace dtf::bench {

namespace {

double meanOf(const std::vector<double>& v) {
    return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

} // namespace

double SwarmShape::meanNearestNeighbour() const {
    return meanOf(nearestNeighbour);
}

double SwarmShape::meanDistanceToCentre() const {
    return meanOf(distanceToCentre);
}

SwarmShape shapeOf(const std::vector<sim::Vec2>& p, const sim::Arena& arena) {
    SwarmShape s;
    s.closestPair = std::numeric_limits<double>::infinity();
    if (p.empty()) {
        return s;
    }
    const double n = static_cast<double>(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < p.size(); ++j) {
            if (j != i) {
                nearest = std::min(nearest, (p[i] - p[j]).length());
            }
        }
        s.nearestNeighbour.push_back(nearest);
        s.closestPair = std::min(s.closestPair, nearest);
        s.distanceToCentre.push_back(p[i].length());
        s.centroid = s.centroid + p[i] * (1.0 / n);
        s.onBlack += (std::abs(p[i].x) >= 0.5) / n;
        s.touchingWall += (arena.signedDistanceToWalls(p[i]) <= SwarmShape::kWallContact) / n;
        bool corner = false;
        for (const sim::Vec2& v : arena.innerVertices()) {
            corner = corner || (p[i] - v).length() <= SwarmShape::kCornerRadius;
        }
        s.inCorner += corner / n;
    }
    for (const sim::Vec2& q : p) {
        s.spread += (q - s.centroid).length() / n;
    }
    return s;
}

} // namespace dtf::bench
