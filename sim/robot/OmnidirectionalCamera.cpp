// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/OmnidirectionalCamera.h"

#include <algorithm>
#include <cstdint>

namespace dtf::sim {

namespace {
constexpr double kBodyRadius2 = epuck::kBodyRadius * epuck::kBodyRadius;

/// Room for n doubles per array, rounded to whole cache lines and kept off multiples of 4 KiB.
std::size_t strideFor(std::size_t n) {
    std::size_t stride = (n + 7) / 8 * 8;
    return stride % 512 == 0 ? stride + 8 : stride;
}
} // namespace

void OmnidirectionalCamera::capture(const RobotBody& self, std::span<const Neighbour> near,
                                    std::span<const RobotBody> robots, const Arena& arena,
                                    std::span<const Colour> blockColours, CameraSummary& summary,
                                    std::vector<CameraBlob>* blobs) {
    static const double robotLedRange = horizontalRange(epuck::kLedHeight);
    static const double wallLedRange = horizontalRange(Arena::kLedHeight);
    constexpr double min2 = kMinimumDistance * kMinimumDistance;
    const auto& walls = arena.walls();

    std::size_t wallLedCount = 0;
    for (std::size_t w = 0; w < walls.size(); ++w) {
        wallLedCount += arena.wallLeds(static_cast<int>(w)).size();
    }
    if (const std::size_t need = 3 * near.size() + wallLedCount; need > stride_) {
        stride_ = strideFor(need);
        leds_.assign(5 * stride_, 0.0);
        ledColours_.assign(stride_, Colour::Off);
    }
    double* const x = leds_.data();
    double* const y = x + stride_;
    double* const qq = y + stride_;
    double* const owner = qq + stride_;     // robot index, -1 for a wall block (a double: one type per lane)
    double* const weight = owner + stride_; // first 1 for a hidden LED, 0 for a seen one; then the weight
    Colour* const colour = ledColours_.data();
    int count = 0;
    // Appends the LED at q when it is within range (written either way: no branch on data).
    const auto add = [&](Vec2 q, double q2, double range2, Colour c, double ownerIndex) {
        x[count] = q.x;
        y[count] = q.y;
        qq[count] = q2;
        owner[count] = ownerIndex;
        weight[count] = 0.0;
        colour[count] = c;
        count += static_cast<int>((q2 <= range2) & (q2 >= min2));
    };

    // 1. Every lit LED in range: the robots' ...
    const double robotRange2 = robotLedRange * robotLedRange;
    for (const Neighbour& n : near) {
        const RobotBody& other = robots[static_cast<std::size_t>(n.index)];
        if (n.distance > robotLedRange + epuck::kLedReach || other.led == Colour::Off) {
            continue;
        }
        for (const Vec2& led : other.ledOffsets) {
            const Vec2 q = n.offset + led;
            add(q, q.squaredLength(), robotRange2, other.led, n.index);
        }
    }
    // ... and the wall blocks': only on walls within range, and only those inside the stretch of wall that
    // the range circle cuts.
    const double wallRange2 = wallLedRange * wallLedRange;
    for (std::size_t w = 0; w < walls.size(); ++w) {
        const Wall& wall = walls[w];
        const double h = wall.signedDistance(self.position);
        if (h > wallLedRange) {
            continue;
        }
        const Vec2 along{wall.inwardNormal.y, -wall.inwardNormal.x}; // unit vector from a to b
        const double s0 = (self.position - wall.a).dot(along);
        const double window = std::sqrt(wallRange2 - h * h);
        const auto& leds = arena.wallLeds(static_cast<int>(w));
        const auto first = std::lower_bound(leds.begin(), leds.end(), s0 - window,
                                            [](const WallLed& l, double v) { return l.along < v; });
        for (auto it = first; it != leds.end() && it->along <= s0 + window; ++it) {
            const Colour c = blockColours[static_cast<std::size_t>(it->block)];
            const Vec2 q = it->position - self.position;
            add(q, c == Colour::Off ? 1e9 : q.squaredLength(), wallRange2, c, -1.0);
        }
    }

    // 2. Occlusion by the robots near enough to stand in a line of sight: weight 1 for a hidden LED. The
    // segment from the camera (origin) to q is hidden by a robot's disc when the disc holds q, or when its
    // centre projects inside the segment within a radius of it (the origin is never inside another robot).
    // One robot at a time over all LEDs, with no branch on data, so that the loop runs in packed
    // arithmetic: for the 3 robots and 9 LEDs typical of 20 robots in the paper's arena, and for the 16
    // and 37 of 100 robots, this measured faster than sorting robots into angular bins first.
    // A robot whose disc lies wholly beyond the farthest LED in range hides none of them (its centre is
    // then farther than that LED plus a radius), so only nearer ones are tested.
    if (count == 0) {
        summary = CameraSummary{};
        return;
    }
    double farthest2 = 0.0;
    for (int i = 0; i < count; ++i) {
        farthest2 = std::max(farthest2, qq[i]);
    }
    const double occluderReach = std::sqrt(farthest2) + epuck::kBodyRadius;
    occluders_.clear();
    for (const Neighbour& n : near) {
        if (n.distance < occluderReach) {
            occluders_.push_back({n.offset, n.index});
        }
    }
    for (const Occluder& o : occluders_) {
        const double cx = o.centre.x, cy = o.centre.y, who = o.index;
        for (int i = 0; i < count; ++i) {
            const double ex = cx - x[i], ey = cy - y[i];
            const double along = cx * x[i] + cy * y[i];
            const double across = cx * y[i] - cy * x[i];
            // Bitwise, not logical, operators: no branches on data, so the loop vectorises.
            const bool inside = (along >= 0.0) & (along <= qq[i]) & (across * across < kBodyRadius2 * qq[i]);
            const bool hit = (inside | (ex * ex + ey * ey < kBodyRadius2)) & (owner[i] != who);
            weight[i] = hit ? 1.0 : weight[i];
        }
    }

    // 3. Weights unit(q) / (d_cm + 1) of the LEDs seen, summed per colour in the world frame and turned
    // into the robot frame once per colour at the end.
    for (int i = 0; i < count; ++i) {
        const double d = std::sqrt(qq[i]);
        weight[i] = (1.0 - weight[i]) / (d * (100.0 * d + 1.0));
    }
    summary = CameraSummary{};
    for (int i = 0; i < count; ++i) {
        const auto k = static_cast<std::size_t>(colour[i]);
        const double w = weight[i];
        summary.count[k] += w > 0.0;
        summary.vector[k] += Vec2{x[i], y[i]} * w;
        if (blobs != nullptr && w > 0.0) {
            const double d = std::sqrt(qq[i]);
            blobs->push_back({colour[i], d * 100.0, self.toLocalDirection(Vec2{x[i], y[i]} * (1.0 / d))});
        }
    }
    for (Vec2& v : summary.vector) {
        v = self.toLocalDirection(v);
    }
}

} // namespace dtf::sim
