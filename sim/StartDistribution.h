// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/RandomGenerator.h"
#include "sim/arena/Arena.h"
#include "sim/arena/FloorPatch.h"

#include <optional>
#include <vector>

namespace dtf::sim {

/// A robot's position and heading.
struct Pose {
    Vec2 position;
    double heading = 0.0;
    bool operator==(const Pose&) const = default;
};

/// Where robots start (docs/model.md, "Start positions").
///
/// Uniform: each robot in turn is drawn uniformly in the arena (rejection sampling: a point in the
/// bounding box, heading uniform in [-pi, pi)) until it is at least `clearance` from every wall and from
/// every robot already placed; at most kAttemptsPerRobot draws per robot. Uniform in a region: the same,
/// keeping only points inside the region (a disc, polygon or half-plane) as well. Fixed: the given poses,
/// whose bodies must lie inside the arena as drawn (a body reaching into a wall's thickness is moved in to
/// touch its inner face). Continued: the poses where an earlier simulation left the robots, taken as they
/// are (robots pressed together or against a wall overlap by a few millimetres there, which the physics
/// resolves in the first step), for a run that carries on from another.
class StartDistribution {
public:
    static constexpr int kAttemptsPerRobot = 1000;
    static constexpr double kDefaultClearance = 0.01;

    /// Uniform in the arena with the default 1-cm clearance.
    StartDistribution() = default;
    static StartDistribution uniform(double clearance = kDefaultClearance);
    static StartDistribution fixed(std::vector<Pose> poses);
    static StartDistribution uniformIn(FloorPatch region, double clearance = kDefaultClearance);
    static StartDistribution continued(std::vector<Pose> poses);

    /// Fixed or continued: the poses are given.
    bool isFixed() const { return fixed_; }
    bool isContinued() const { return continued_; }
    const std::vector<Pose>& poses() const { return poses_; }
    const std::optional<FloorPatch>& region() const { return region_; }
    double clearance() const { return clearance_; }

    /// The most robots of this radius that the arena can hold with the clearance (a packing bound; random
    /// placement may fail before it).
    static int capacity(const Arena& arena, double robotRadius, double clearance);

    /// Draws `count` start poses. Throws std::invalid_argument with a one-line reason when they cannot be
    /// placed (too many robots, fixed list of the wrong size or outside the arena).
    std::vector<Pose> draw(const Arena& arena, int count, double robotRadius,
                           base::RandomGenerator& rng) const;

    bool operator==(const StartDistribution&) const = default;

private:
    bool fixed_ = false;
    bool continued_ = false;
    double clearance_ = kDefaultClearance;
    std::vector<Pose> poses_;
    std::optional<FloorPatch> region_;
};

} // namespace dtf::sim
