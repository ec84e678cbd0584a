// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/OmnidirectionalCamera.h"

namespace dtf::sim {

namespace {
constexpr int kMaxOccluders = 128;
constexpr double kBodyRadius2 = epuck::kBodyRadius * epuck::kBodyRadius;

/// A point without default member initialisers, so arrays of it cost nothing to create.
struct Point {
    double x, y;
};

/// True when the segment from the origin to q (with inverseLength2 = 1 / |q|^2) passes through the disc
/// of radius^2 r2 centred at c.
inline bool segmentHitsDisc(Vec2 q, double inverseLength2, Point c, double r2) {
    double t = (c.x * q.x + c.y * q.y) * inverseLength2;
    t = std::fmin(std::fmax(t, 0.0), 1.0);
    const double dx = c.x - q.x * t;
    const double dy = c.y - q.y * t;
    return dx * dx + dy * dy < r2;
}

/// The robots near the observer (at the origin) that may stand in a line of sight. Left uninitialised but
/// for `count`: this is built for every robot at every step.
struct Occluders {
    Point centre[kMaxOccluders];
    double distance[kMaxOccluders];
    int index[kMaxOccluders];
    int count = 0;

    /// Broad phase: the occluders that may hide anything within `spread` of `target`, into out.
    int select(Vec2 target, double targetDistance, double spread, int owner, Point* out) const {
        const double reach = epuck::kBodyRadius + spread;
        const double inverse = 1.0 / (targetDistance * targetDistance);
        int n = 0;
        for (int k = 0; k < count; ++k) {
            if (index[k] == owner || distance[k] - epuck::kBodyRadius > targetDistance + spread) {
                continue;
            }
            if (segmentHitsDisc(target, inverse, centre[k], reach * reach)) {
                out[n++] = centre[k];
            }
        }
        return n;
    }
};

inline bool visible(Vec2 q, double qq, const Point* candidates, int n) {
    if (n == 0) {
        return true;
    }
    const double inverse = 1.0 / qq;
    for (int k = 0; k < n; ++k) {
        if (segmentHitsDisc(q, inverse, candidates[k], kBodyRadius2)) {
            return false;
        }
    }
    return true;
}
} // namespace

void OmnidirectionalCamera::capture(const RobotBody& self, std::span<const Neighbour> near,
                                    std::span<const RobotBody> robots, const Arena& arena,
                                    std::span<const Colour> blockColours, CameraSummary& summary,
                                    std::vector<CameraBlob>* blobs) const {
    static const double robotLedRange = horizontalRange(epuck::kLedHeight);
    static const double wallLedRange = horizontalRange(Arena::kLedHeight);
    constexpr double min2 = kMinimumDistance * kMinimumDistance;

    Occluders occluders;
    for (const Neighbour& n : near) {
        if (n.distance < kRobotReach + epuck::kBodyRadius && occluders.count < kMaxOccluders) {
            occluders.centre[occluders.count] = {n.offset.x, n.offset.y};
            occluders.distance[occluders.count] = n.distance;
            occluders.index[occluders.count] = n.index;
            ++occluders.count;
        }
    }
    Point candidates[kMaxOccluders];

    // Sums are kept in the world frame and turned into the robot frame once per colour at the end.
    summary = CameraSummary{};
    auto addBlob = [&](Colour colour, Vec2 q, double qq) {
        const double d = std::sqrt(qq);
        const auto c = static_cast<std::size_t>(colour);
        ++summary.count[c];
        summary.vector[c] += q * (1.0 / (d * (100.0 * d + 1.0))); // unit(q) / (d_cm + 1)
        if (blobs != nullptr) {
            blobs->push_back({colour, d * 100.0, self.toLocalDirection(q * (1.0 / d))});
        }
    };

    // Robots' LEDs.
    const double robotRange2 = robotLedRange * robotLedRange;
    for (const Neighbour& n : near) {
        const RobotBody& other = robots[static_cast<std::size_t>(n.index)];
        if (n.distance > robotLedRange + epuck::kLedReach || other.led == Colour::Off) {
            continue;
        }
        const int nc =
            occluders.count > 1 ? occluders.select(n.offset, n.distance, epuck::kLedReach, n.index, candidates) : 0;
        for (const Vec2& led : other.ledOffsets) {
            const Vec2 q = n.offset + led;
            const double qq = q.squaredLength();
            if (qq <= robotRange2 && qq >= min2 && visible(q, qq, candidates, nc)) {
                addBlob(other.led, q, qq);
            }
        }
    }

    // Wall blocks' LEDs: only on walls within range, and only blocks inside the stretch of wall that the
    // range circle cuts.
    const auto& walls = arena.walls();
    const auto& blocks = arena.blocks();
    const auto perWall = static_cast<std::size_t>(arena.blocksPerWall());
    const double wallRange2 = wallLedRange * wallLedRange;
    for (std::size_t w = 0; w < walls.size(); ++w) {
        const Wall& wall = walls[w];
        const double h = wall.signedDistance(self.position);
        if (h > wallLedRange) {
            continue;
        }
        const Vec2 along{wall.inwardNormal.y, -wall.inwardNormal.x}; // unit vector from a to b
        const double s0 = (self.position - wall.a).dot(along);
        const double window = std::sqrt(wallRange2 - h * h) + Arena::kLedOffset;
        for (std::size_t j = 0; j < perWall; ++j) {
            const std::size_t b = w * perWall + j;
            const WallBlock& block = blocks[b];
            const Colour colour = blockColours[b];
            if (colour == Colour::Off || std::fabs((block.centre - wall.a).dot(along) - s0) > window) {
                continue;
            }
            int nc = 0;
            if (occluders.count > 0) {
                const Vec2 centre = block.centre - self.position;
                nc = occluders.select(centre, centre.length(), Arena::kLedOffset, -1, candidates);
            }
            for (const Vec2& led : block.leds) {
                const Vec2 q = led - self.position;
                const double qq = q.squaredLength();
                if (qq <= wallRange2 && qq >= min2 && visible(q, qq, candidates, nc)) {
                    addBlob(colour, q, qq);
                }
            }
        }
    }
    for (Vec2& v : summary.vector) {
        v = self.toLocalDirection(v);
    }
}

} // namespace dtf::sim
