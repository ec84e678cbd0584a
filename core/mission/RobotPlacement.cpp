// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/mission/RobotPlacement.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace dtf::core {

using sim::Vec2;

namespace {
/// Whether p is allowed beside `robots`, leaving out those for which `skip(j)` holds (the robot being
/// placed, or a group being moved together); `why` says what is in the way.
bool allowedAt(const sim::Arena& arena, const std::vector<Vec2>& robots,
               const std::function<bool(std::size_t)>& skip, Vec2 p, const PlacementRules& r,
               std::string* why = nullptr) {
    if (arena.signedDistanceToWalls(p) < r.wallClearance - 1e-12) {
        if (why) {
            *why = "outside the arena";
        }
        return false;
    }
    for (std::size_t j = 0; j < robots.size(); ++j) {
        if (!(skip && skip(j)) && (robots[j] - p).length() < r.robotSpacing - 1e-12) {
            if (why) {
                *why = "onto robot " + std::to_string(j + 1);
            }
            return false;
        }
    }
    return true;
}

} // namespace

Placement placeRobot(const sim::Arena& arena, const std::vector<Vec2>& robots, int index, Vec2 wanted,
                     const PlacementRules& rules) {
    const auto self = [index](std::size_t j) { return static_cast<int>(j) == index; };
    std::string why;
    if (allowedAt(arena, robots, self, wanted, rules, &why)) {
        return {wanted, ""};
    }
    // The nearest allowed place: pushed off the walls and off each robot it overlaps, until nothing moves.
    Vec2 p = wanted;
    for (int pass = 0; pass < 20; ++pass) {
        p = arena.pushedInside(p, rules.wallClearance);
        bool moved = false;
        for (std::size_t j = 0; j < robots.size(); ++j) {
            if (static_cast<int>(j) == index) {
                continue;
            }
            const Vec2 away = p - robots[j];
            const double d = away.length();
            if (d < rules.robotSpacing) {
                const Vec2 unit = d > 1e-9 ? away * (1.0 / d) : Vec2{1.0, 0.0};
                p = robots[j] + unit * (rules.robotSpacing + 1e-9);
                moved = true;
            }
        }
        if (!moved && allowedAt(arena, robots, self, p, rules)) {
            return {p, "cannot be dropped " + why + ": placed at the nearest free place"};
        }
    }
    // Crowded: the farthest allowed point on the way there.
    const Vec2 from = robots[static_cast<std::size_t>(index)];
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < 30; ++k) {
        const double mid = 0.5 * (lo + hi);
        (allowedAt(arena, robots, self, from + (wanted - from) * mid, rules) ? lo : hi) = mid;
    }
    return {from + (wanted - from) * lo, "cannot be dropped " + why + ": stopped on the way"};
}

GroupMove moveRobots(const sim::Arena& arena, const std::vector<Vec2>& robots, const std::vector<int>& moving,
                     Vec2 delta, const PlacementRules& rules) {
    std::vector<bool> isMoving(robots.size(), false);
    for (int i : moving) {
        isMoving.at(static_cast<std::size_t>(i)) = true;
    }
    const auto tryFraction = [&](double f, std::string* why) {
        std::vector<Vec2> out = robots;
        for (int i : moving) {
            out[static_cast<std::size_t>(i)] += delta * f;
        }
        // Against the walls and the robots that stay; the moved ones keep their spacing.
        const auto moved = [&isMoving](std::size_t j) { return static_cast<bool>(isMoving[j]); };
        for (int i : moving) {
            if (!allowedAt(arena, out, moved, out[static_cast<std::size_t>(i)], rules, why)) {
                if (why) {
                    *why = "robot " + std::to_string(i + 1) + " would go " + *why;
                }
                return std::vector<Vec2>{};
            }
        }
        return out;
    };
    // Along the way, not only at its end: the group stops at the first wall or robot it meets instead of
    // jumping over a robot to a free place beyond it, and the reason names what it met. Steps of at most a
    // centimetre, far less than a robot's width, so that nothing is stepped over.
    const int steps = std::max(64, static_cast<int>(std::ceil(delta.length() / 0.01)));
    std::string why;
    int free = 0;
    while (free < steps && !tryFraction(static_cast<double>(free + 1) / steps, &why).empty()) {
        ++free;
    }
    if (free == steps) {
        return {tryFraction(1.0, nullptr), ""};
    }
    // Between the last free step and the first blocked one, to a thousandth of a step.
    double lo = static_cast<double>(free) / steps, hi = static_cast<double>(free + 1) / steps;
    for (int k = 0; k < 10; ++k) {
        const double mid = 0.5 * (lo + hi);
        (tryFraction(mid, nullptr).empty() ? hi : lo) = mid;
    }
    if (lo == 0.0) {
        return {robots, "cannot move: " + why};
    }
    return {tryFraction(lo, nullptr), "stopped: " + why};
}

std::string placementProblem(const sim::Arena& arena, const std::vector<Vec2>& robots,
                             const PlacementRules& rules) {
    for (std::size_t i = 0; i < robots.size(); ++i) {
        if (arena.signedDistanceToWalls(robots[i]) < rules.wallClearance - 1e-12) {
            return "robot " + std::to_string(i + 1) + " is not wholly inside the arena";
        }
        for (std::size_t j = 0; j < i; ++j) {
            if ((robots[j] - robots[i]).length() < rules.robotSpacing - 1e-12) {
                return "robot " + std::to_string(i + 1) + " overlaps robot " + std::to_string(j + 1);
            }
        }
    }
    return "";
}

std::vector<Vec2> centredGrid(int count) {
    const int rows = (count + 4) / 5;
    std::vector<Vec2> out;
    for (int i = 0; i < count; ++i) {
        out.push_back({0.1 * (i % 5 - 2), 0.1 * (0.5 * (rows - 1) - i / 5)});
    }
    return out;
}

std::vector<Vec2> mirrored(const std::vector<Vec2>& robots, MirrorAxis axis) {
    std::vector<Vec2> out = robots;
    for (Vec2& p : out) {
        (axis == MirrorAxis::LeftRight ? p.x : p.y) *= -1.0;
    }
    return out;
}

bool Region::contains(Vec2 p) const {
    if (polygon.empty()) {
        return (p - centre).length() <= radius;
    }
    // Even-odd rule.
    bool inside = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Vec2 a = polygon[i], b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
            inside = !inside;
        }
    }
    return inside;
}

std::vector<Vec2> scattered(const sim::Arena& arena, const Region& region, int count,
                            base::RandomGenerator& rng, const PlacementRules& rules) {
    Vec2 lo = region.centre - Vec2{region.radius, region.radius},
         hi = region.centre + Vec2{region.radius, region.radius};
    if (!region.polygon.empty()) {
        lo = hi = region.polygon.front();
        for (const Vec2& v : region.polygon) {
            lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
            hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
        }
    }
    std::vector<Vec2> out;
    for (int attempt = 0; attempt < 200'000 && static_cast<int>(out.size()) < count; ++attempt) {
        const Vec2 p{rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y)};
        if (region.contains(p) && allowedAt(arena, out, {}, p, rules)) {
            out.push_back(p);
        }
    }
    if (static_cast<int>(out.size()) < count) {
        throw std::invalid_argument("the region holds only " + std::to_string(out.size()) + " of " +
                                    std::to_string(count) +
                                    " robots inside the arena and apart: draw it larger");
    }
    return out;
}

} // namespace dtf::core
