// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/StartDistribution.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dtf::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

StartDistribution StartDistribution::uniform(double clearance) {
    StartDistribution d;
    d.clearance_ = clearance;
    return d;
}

StartDistribution StartDistribution::fixed(std::vector<Pose> poses) {
    StartDistribution d;
    d.fixed_ = true;
    d.poses_ = std::move(poses);
    return d;
}

StartDistribution StartDistribution::continued(std::vector<Pose> poses) {
    StartDistribution d = fixed(std::move(poses));
    d.continued_ = true;
    return d;
}

StartDistribution StartDistribution::uniformIn(FloorPatch region, double clearance) {
    StartDistribution d;
    d.clearance_ = clearance;
    d.region_ = std::move(region);
    return d;
}

int StartDistribution::capacity(const Arena& arena, double robotRadius, double clearance) {
    // Discs of radius r + clearance/2 with centres at least r + clearance inside: hexagonal packing
    // density pi / sqrt(12) over the shrunk area is an upper bound.
    const double r = robotRadius + 0.5 * clearance;
    const double density = kPi / std::sqrt(12.0);
    return static_cast<int>(std::floor(arena.area() * density / (kPi * r * r)));
}

std::vector<Pose> StartDistribution::draw(const Arena& arena, int count, double robotRadius,
                                          base::RandomGenerator& rng) const {
    if (count < 0) {
        throw std::invalid_argument("robot count must not be negative, got " + std::to_string(count));
    }
    const double wallMargin = robotRadius + clearance_;
    const double minGap = 2.0 * robotRadius + clearance_;
    if (fixed_) {
        if (static_cast<int>(poses_.size()) != count) {
            throw std::invalid_argument("start poses: " + std::to_string(poses_.size()) + " given for " +
                                        std::to_string(count) + " robots");
        }
        std::vector<Pose> poses = poses_;
        if (continued_) {
            return poses;
        }
        for (std::size_t i = 0; i < poses_.size(); ++i) {
            // The body must lie inside the arena as drawn; where it reaches into a wall's thickness it
            // starts touching the wall's inner face instead.
            if (arena.signedDistanceToOutline(poses_[i].position) < robotRadius) {
                throw std::invalid_argument("start pose " + std::to_string(i) + " is not inside the arena");
            }
            poses[i].position = arena.pushedInside(poses_[i].position, robotRadius);
            for (std::size_t j = 0; j < i; ++j) {
                if ((poses_[i].position - poses_[j].position).length() < 2.0 * robotRadius) {
                    throw std::invalid_argument("start poses " + std::to_string(j) + " and " +
                                                std::to_string(i) + " overlap");
                }
            }
        }
        return poses;
    }
    const int cap = capacity(arena, robotRadius, clearance_);
    if (count > cap) {
        throw std::invalid_argument("the arena cannot hold " + std::to_string(count) + " robots (at most " +
                                    std::to_string(cap) + " fit)");
    }
    std::vector<Pose> poses;
    poses.reserve(static_cast<std::size_t>(count));
    const Vec2 lo = arena.lowerCorner();
    const Vec2 hi = arena.upperCorner();
    // A region may cover a small part of the bounding box: more draws, so that it fills as well.
    const int attempts = region_ ? 50 * kAttemptsPerRobot : kAttemptsPerRobot;
    for (int i = 0; i < count; ++i) {
        bool placed = false;
        for (int attempt = 0; attempt < attempts && !placed; ++attempt) {
            const Vec2 p{rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y)};
            const double heading = rng.uniform(-kPi, kPi);
            if (!arena.contains(p, wallMargin) || (region_ && !region_->contains(p))) {
                continue;
            }
            bool clear = true;
            for (const Pose& q : poses) {
                if ((q.position - p).squaredLength() < minGap * minGap) {
                    clear = false;
                    break;
                }
            }
            if (clear) {
                poses.push_back({p, heading});
                placed = true;
            }
        }
        if (!placed) {
            throw std::invalid_argument("could not place robot " + std::to_string(i) + " of " +
                                        std::to_string(count) + " after " + std::to_string(attempts) +
                                        " random tries: too many robots for the " +
                                        (region_ ? "start region" : "arena"));
        }
    }
    return poses;
}

} // namespace dtf::sim
