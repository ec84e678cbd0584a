// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Arena.h"
#include "sim/math/Vec2.h"

#include <vector>

namespace dtf::bench {

/// What one snapshot of a swarm looks like beyond its means: every robot's distance to its nearest peer
/// and to the arena's centre, where the swarm as a whole is, its closest pair, and how many robots are
/// on black, against a wall or in a corner.
struct SwarmShape {
    /// A robot touches a wall when its centre is this close to a wall's inner face: its body's radius
    /// (0.035 m) and 5 mm, so a robot pressed against a wall or sliding along it counts.
    static constexpr double kWallContact = 0.040;
    /// A robot is in a corner when its centre is this close to a corner of the walls' inner faces.
    static constexpr double kCornerRadius = 0.10;

    std::vector<double> nearestNeighbour; // per robot, m
    std::vector<double> distanceToCentre; // per robot, m
    sim::Vec2 centroid;
    double spread = 0.0;      // mean distance of a robot to the centroid, m
    double closestPair = 0.0; // smallest centre distance of two robots, m
    double onBlack = 0.0;     // fractions of the robots
    double touchingWall = 0.0;
    double inCorner = 0.0;

    double meanNearestNeighbour() const;
    double meanDistanceToCentre() const;
};

/// The shape of the swarm at positions p in the arena. "On black" is the reference scenario's floor:
/// |x| >= 0.5 in our frame (the hexagon's two pointed ends).
SwarmShape shapeOf(const std::vector<sim::Vec2>& p, const sim::Arena& arena);

} // namespace dtf::bench
