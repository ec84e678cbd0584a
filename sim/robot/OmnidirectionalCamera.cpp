// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/OmnidirectionalCamera.h"

namespace dtf::sim {

namespace {
/// True when the segment from the origin to q passes through the disc of radius r at c.
inline bool segmentHitsDisc(Vec2 q, double qq, Vec2 c, double r2) {
    double t = c.dot(q) / qq;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    return (c - q * t).squaredLength() < r2;
}
} // namespace

void OmnidirectionalCamera::capture(const RobotBody& self, std::span<const Neighbour> near,
                                    std::span<const RobotBody> robots, const Arena& arena,
                                    std::span<const Colour> blockColours, std::vector<CameraBlob>& out) const {
    static const double robotLedRange2 = [] {
        const double r = horizontalRange(epuck::kLedHeight);
        return r * r;
    }();
    static const double wallLedRange = horizontalRange(Arena::kLedHeight);
    constexpr double min2 = kMinimumDistance * kMinimumDistance;
    constexpr double r2 = epuck::kBodyRadius * epuck::kBodyRadius;

    // Occluders: robots close enough to stand between the camera and anything it can see.
    Neighbour occluders[64];
    int occluderCount = 0;
    for (const Neighbour& n : near) {
        if (n.distance < kRobotReach + epuck::kBodyRadius && occluderCount < 64) {
            occluders[occluderCount++] = n;
        }
    }
    auto visible = [&](Vec2 q, double qq, int owner) {
        for (int k = 0; k < occluderCount; ++k) {
            if (occluders[k].index != owner && segmentHitsDisc(q, qq, occluders[k].offset, r2)) {
                return false;
            }
        }
        return true;
    };

    for (const Neighbour& n : near) {
        if (n.distance > kRobotReach) {
            continue;
        }
        const RobotBody& other = robots[static_cast<std::size_t>(n.index)];
        if (other.led == Colour::Off) {
            continue;
        }
        for (const Vec2& led : epuck::kLedPositions) {
            const Vec2 q = n.offset + led.rotated(other.cosHeading, other.sinHeading);
            const double qq = q.squaredLength();
            if (qq > robotLedRange2 || qq < min2 || !visible(q, qq, n.index)) {
                continue;
            }
            const double d = std::sqrt(qq);
            out.push_back({other.led, d * 100.0, self.toLocalDirection(q / d)});
        }
    }

    const auto& blocks = arena.blocks();
    if (arena.signedDistanceToWalls(self.position) > wallLedRange) {
        return;
    }
    const double wallRange2 = wallLedRange * wallLedRange;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        const Colour colour = blockColours[b];
        if (colour == Colour::Off) {
            continue;
        }
        for (const Vec2& led : blocks[b].leds) {
            const Vec2 q = led - self.position;
            const double qq = q.squaredLength();
            if (qq > wallRange2 || qq < min2 || !visible(q, qq, -1)) {
                continue;
            }
            const double d = std::sqrt(qq);
            out.push_back({colour, d * 100.0, self.toLocalDirection(q / d)});
        }
    }
}

} // namespace dtf::sim
