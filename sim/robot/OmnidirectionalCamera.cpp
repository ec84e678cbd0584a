// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/OmnidirectionalCamera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace dtf::sim {

namespace {
constexpr double kMinimum2 =
    OmnidirectionalCamera::kMinimumDistance * OmnidirectionalCamera::kMinimumDistance;
/// Along the line of sight from the camera to a wall LED, the fraction after which the line is below the
/// top of a body: (12.2 - 7.6) / (12.2 - 6.7).
constexpr double kBelowTop = (OmnidirectionalCamera::kHeight - epuck::kBodyHeight) /
                             (OmnidirectionalCamera::kHeight - Arena::kLedHeight);

bool inSquare(Vec2 q) {
    return std::abs(q.x) < OmnidirectionalCamera::kHalfRange &&
           std::abs(q.y) < OmnidirectionalCamera::kHalfRange;
}

/// The stretch [lo, hi] of the line a + s u (u a unit vector) that lies inside the square about p.
std::pair<double, double> stretchInSquare(Vec2 a, Vec2 u, Vec2 p) {
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    const double r = OmnidirectionalCamera::kHalfRange;
    for (const auto& [start, along, centre] : {std::tuple{a.x, u.x, p.x}, std::tuple{a.y, u.y, p.y}}) {
        if (std::abs(along) < 1e-12) {
            if (std::abs(start - centre) >= r) {
                return {1.0, 0.0};
            }
            continue;
        }
        double s0 = (centre - r - start) / along, s1 = (centre + r - start) / along;
        if (s0 > s1) {
            std::swap(s0, s1);
        }
        lo = std::max(lo, s0);
        hi = std::min(hi, s1);
    }
    return {lo, hi};
}

/// One seen LED into the summary (and the blob list). Inlined: each LED's square root and division are a
/// long chain, and only inlined can the next LED's start before this one's ends.
[[gnu::always_inline]] inline void addBlob(const RobotBody& self, Vec2 q, Colour c, CameraSummary& summary,
                                           std::vector<CameraBlob>* blobs) {
    const double d = q.length();
    const auto k = static_cast<std::size_t>(c);
    ++summary.count[k];
    // (q / d) / (d_cm + 1), summed in the world frame and turned into the robot's once per colour.
    summary.vector[k] += q * (1.0 / (d * (100.0 * d + 1.0)));
    if (blobs != nullptr) {
        blobs->push_back({c, d * 100.0, self.toLocalDirection(q * (1.0 / d))});
    }
}
} // namespace

bool OmnidirectionalCamera::hidesWallLed(Vec2 occluder, Vec2 led) {
    // The line from the camera (origin) to the LED enters the occluder's disc at the smaller root t of
    // |t led - occluder| = r; it hides the LED when 0 <= t <= 1 and the line is below the body's top
    // there. A disc that holds the camera is not entered (a line leaving a shape does not hit it).
    const double a = led.squaredLength();
    const double b = led.dot(occluder);
    const double c = occluder.squaredLength() - epuck::kBodyRadius * epuck::kBodyRadius;
    if (c <= 0.0) {
        return false;
    }
    const double disc = b * b - a * c;
    if (disc < 0.0 || b <= 0.0) {
        return false;
    }
    const double t = (b - std::sqrt(disc)) / a;
    return t >= kBelowTop && t <= 1.0;
}

void OmnidirectionalCamera::capture(const RobotBody& self, std::span<const Neighbour> near,
                                    std::span<const RobotBody> robots, const Arena& arena,
                                    std::span<const Colour> blockColours, CameraSummary& summary,
                                    std::vector<CameraBlob>* blobs) {
    summary.clear();
    // 1. The robots' lit LEDs in the square: none is ever hidden.
    for (const Neighbour& n : near) {
        const RobotBody& other = robots[static_cast<std::size_t>(n.index)];
        constexpr double kCentreRange = kHalfRange + epuck::kLedReach; // beyond it no LED of the robot is in
        if (other.led == Colour::Off || n.distance > kRobotReach || std::abs(n.offset.x) > kCentreRange ||
            std::abs(n.offset.y) > kCentreRange) {
            continue;
        }
        for (const Vec2& led : other.ledOffsets) {
            const Vec2 q = n.offset + led;
            if (inSquare(q) && q.squaredLength() >= kMinimum2) {
                addBlob(self, q, other.led, summary, blobs);
            }
        }
    }
    // 2. The wall blocks' lit LEDs in the square, walked along each wall the square reaches, unless a robot
    // near the LED's end of the line of sight hides them.
    const auto& walls = arena.walls();
    for (std::size_t w = 0; w < walls.size(); ++w) {
        const Wall& wall = walls[w];
        if (wall.signedDistance(self.position) > kLongestSight + Arena::kLedInset) {
            continue;
        }
        const Vec2 along{wall.inwardNormal.y, -wall.inwardNormal.x}; // unit vector from a to b
        // The LEDs lie on a line parallel to the face, kLedInset in front of it.
        const Vec2 ledLine = wall.a + wall.inwardNormal * Arena::kLedInset;
        const auto [lo, hi] = stretchInSquare(ledLine, along, self.position);
        if (lo > hi) {
            continue;
        }
        // Only robots near this wall's LEDs can hide one: those within the largest reach below of the LED
        // line (offsets from the camera, relative to which the LEDs are taken).
        const double maxReach = (1.0 - kBelowTop) * kLongestSight + epuck::kBodyRadius;
        occluders_.clear();
        for (const Neighbour& n : near) {
            if (wall.signedDistance(self.position + n.offset) - Arena::kLedInset <= maxReach) {
                occluders_.push_back(n.offset);
            }
        }
        const auto& leds = arena.wallLeds(static_cast<int>(w));
        const auto first = std::lower_bound(leds.begin(), leds.end(), lo,
                                            [](const WallLed& l, double v) { return l.along < v; });
        for (auto it = first; it != leds.end() && it->along <= hi; ++it) {
            const Colour c = blockColours[static_cast<std::size_t>(it->block)];
            const Vec2 q = it->position - self.position;
            if (c == Colour::Off || !inSquare(q) || q.squaredLength() < kMinimum2) {
                continue;
            }
            // Only a robot whose disc reaches the last (1 - kBelowTop) of the line can hide the LED.
            const double reach = (1.0 - kBelowTop) * q.length() + epuck::kBodyRadius;
            bool hidden = false;
            for (const Vec2& o : occluders_) {
                if ((o - q).squaredLength() <= reach * reach && hidesWallLed(o, q)) {
                    hidden = true;
                    break;
                }
            }
            if (!hidden) {
                addBlob(self, q, c, summary, blobs);
            }
        }
    }
    for (Vec2& v : summary.vector) {
        v = self.toLocalDirection(v);
    }
}

} // namespace dtf::sim
