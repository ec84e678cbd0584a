// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/OmnidirectionalCamera.h"

#include <algorithm>
#include <cstdint>

namespace dtf::sim {

namespace {
constexpr double kBodyRadius2 = epuck::kBodyRadius * epuck::kBodyRadius;

/// A monotone stand-in for the angle of (x, y): 0..4 counter-clockwise from +x, one quadrant per unit, one
/// division and no trigonometry. It grows at most 1 unit per radian, so an angular interval of half-width
/// a radians around a direction lies within +-a units of its diamond angle.
inline double diamondAngle(double x, double y) {
    if (y >= 0.0) {
        return x >= 0.0 ? y / (x + y) : 1.0 - x / (-x + y);
    }
    return x < 0.0 ? 2.0 - y / (-x - y) : 3.0 + x / (x - y);
}

/// The robots around the observer (at the origin) that may stand in a line of sight, sorted into angular
/// bins: an LED is tested exactly only against the robots whose angular extent covers its bin.
class OcclusionMap {
public:
    static constexpr int kBins = 32; // 8 per quadrant
    static constexpr int kPerBin = 24;

    /// Few robots are simply all tested; binning pays from about this many on.
    static constexpr int kDirectLimit = 8;

    void add(int owner, Vec2 centre, double distance) {
        if (count_ == kMaxOccluders) {
            overflow_ = true;
            return;
        }
        const int k = count_++;
        x_[k] = centre.x;
        y_[k] = centre.y;
        d_[k] = distance;
        owner_[k] = owner;
    }

    /// Sorts the robots into the bins (when there are enough of them to make it worth it).
    void prepare() {
        if (count_ <= kDirectLimit || overflow_) {
            direct_ = true;
            return;
        }
        for (int k = 0; k < count_; ++k) {
            bin(k);
        }
    }

private:
    void bin(int k) {
        const double distance = d_[k];
        // Half-width of the disc seen from the origin: asin(r/d) <= r / sqrt(d^2 - r^2).
        const double d2 = distance * distance - kBodyRadius2;
        const double halfWidth = d2 > 1e-12 ? epuck::kBodyRadius / std::sqrt(d2) : 4.0;
        const double p = diamondAngle(x_[k], y_[k]) * (kBins / 4.0);
        const double w = halfWidth * (kBins / 4.0);
        if (2.0 * w + 2.0 >= kBins) {
            everywhere_[everywhereCount_++] = static_cast<std::uint8_t>(k);
            return;
        }
        const int first = static_cast<int>(std::floor(p - w));
        const int last = static_cast<int>(std::floor(p + w));
        for (int b = first; b <= last; ++b) {
            const int bin = b & (kBins - 1);
            if (binCount_[bin] == kPerBin) {
                overflow_ = direct_ = true; // too crowded for bins: test every robot
                continue;
            }
            bins_[bin][binCount_[bin]++] = static_cast<std::uint8_t>(k);
        }
    }

public:
    /// True when no robot other than `owner` hides the point q. Tests every candidate without an early
    /// exit: the candidates are few and a data-dependent exit would mispredict.
    bool visible(Vec2 q, double qq, int owner) const {
        if (direct_) {
            for (int k = 0; k < count_; ++k) {
                if (hides(k, q, qq, owner)) {
                    return false;
                }
            }
            return true;
        }
        for (int i = 0; i < everywhereCount_; ++i) {
            if (hides(everywhere_[i], q, qq, owner)) {
                return false;
            }
        }
        const int bin = static_cast<int>(diamondAngle(q.x, q.y) * (kBins / 4.0)) & (kBins - 1);
        for (int i = 0; i < binCount_[bin]; ++i) {
            if (hides(bins_[bin][i], q, qq, owner)) {
                return false;
            }
        }
        return true;
    }

private:
    static constexpr int kMaxOccluders = 255;

    /// Whether the segment from the origin to q (|q|^2 = qq) passes through the disc of robot k: the disc
    /// holds q, or its centre projects inside the segment within a radius of it. (The origin itself is
    /// never inside another robot.) No division: this runs for every LED and nearby robot.
    bool hides(int k, Vec2 q, double qq, int owner) const {
        const double cx = x_[k], cy = y_[k];
        const double ex = cx - q.x, ey = cy - q.y;
        const double along = cx * q.x + cy * q.y;
        const double across = cx * q.y - cy * q.x;
        // Bitwise, not logical, operators: the outcome is data-dependent, so branches would mispredict.
        const bool inside = (along >= 0.0) & (along <= qq) & (across * across < kBodyRadius2 * qq);
        return (inside | (ex * ex + ey * ey < kBodyRadius2)) & (owner_[k] != owner);
    }

    // Left uninitialised but for the counts: this is built for every robot at every step.
    double x_[kMaxOccluders];
    double y_[kMaxOccluders];
    double d_[kMaxOccluders];
    int owner_[kMaxOccluders];
    std::uint8_t bins_[kBins][kPerBin];
    std::uint8_t everywhere_[kMaxOccluders];
    std::uint8_t binCount_[kBins] = {};
    int count_ = 0;
    int everywhereCount_ = 0;
    bool overflow_ = false;
    bool direct_ = false;
};
} // namespace

void OmnidirectionalCamera::capture(const RobotBody& self, std::span<const Neighbour> near,
                                    std::span<const RobotBody> robots, const Arena& arena,
                                    std::span<const Colour> blockColours, CameraSummary& summary,
                                    std::vector<CameraBlob>* blobs) const {
    static const double robotLedRange = horizontalRange(epuck::kLedHeight);
    static const double wallLedRange = horizontalRange(Arena::kLedHeight);
    constexpr double min2 = kMinimumDistance * kMinimumDistance;

    OcclusionMap occlusion;
    for (const Neighbour& n : near) {
        if (n.distance < kRobotReach + epuck::kBodyRadius) {
            occlusion.add(n.index, n.offset, n.distance);
        }
    }
    occlusion.prepare();

    // Sums are kept in the world frame and turned into the robot frame once per colour at the end.
    summary = CameraSummary{};
    // Adds the LED at q when `seen`; computed either way, since whether an LED is seen is unpredictable.
    auto addBlob = [&](Colour colour, Vec2 q, double qq, bool seen) {
        const double d = std::sqrt(qq);
        const auto c = static_cast<std::size_t>(colour);
        summary.count[c] += seen;
        summary.vector[c] +=
            q * (static_cast<double>(seen) / (d * (100.0 * d + 1.0))); // unit(q) / (d_cm + 1)
        if (blobs != nullptr && seen) {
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
        for (const Vec2& led : other.ledOffsets) {
            const Vec2 q = n.offset + led;
            const double qq = q.squaredLength();
            if (qq <= robotRange2 && qq >= min2 && occlusion.visible(q, qq, n.index)) {
                addBlob(other.led, q, qq, true);
            }
        }
    }

    // Wall blocks' LEDs: only on walls within range, and only the LEDs inside the stretch of wall that the
    // range circle cuts.
    const auto& walls = arena.walls();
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
                                            [](const WallLed& l, double x) { return l.along < x; });
        for (auto it = first; it != leds.end() && it->along <= s0 + window; ++it) {
            const Colour colour = blockColours[static_cast<std::size_t>(it->block)];
            const Vec2 q = it->position - self.position;
            const double qq = q.squaredLength();
            if (colour != Colour::Off && qq <= wallRange2 && qq >= min2 && occlusion.visible(q, qq, -1)) {
                addBlob(colour, q, qq, true);
            }
        }
    }
    for (Vec2& v : summary.vector) {
        v = self.toLocalDirection(v);
    }
}

} // namespace dtf::sim
