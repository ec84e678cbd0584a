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
    /// True when no robot other than `owner` hides the point q; through the bins (the crowded case).
    bool visibleThroughBins(Vec2 q, double qq, double owner) const {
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

    /// hidden[i] = 1 when robot LED/point i (x, y, |.|^2, owner) is hidden, else 0. With few robots, one
    /// robot at a time over all points, in packed arithmetic; with many, point by point through the bins.
    void markHidden(const double* x, const double* y, const double* qq, const double* owner, int n,
                    double* hidden) const {
        for (int i = 0; i < n; ++i) {
            hidden[i] = 0.0;
        }
        if (!direct_) {
            for (int i = 0; i < n; ++i) {
                hidden[i] = visibleThroughBins({x[i], y[i]}, qq[i], owner[i]) ? 0.0 : 1.0;
            }
            return;
        }
        for (int k = 0; k < count_; ++k) {
            for (int i = 0; i < n; ++i) {
                hidden[i] = hides(k, {x[i], y[i]}, qq[i], owner[i]) ? 1.0 : hidden[i];
            }
        }
    }

private:
    static constexpr int kMaxOccluders = 255;

    /// Whether the segment from the origin to q (|q|^2 = qq) passes through the disc of robot k: the disc
    /// holds q, or its centre projects inside the segment within a radius of it. (The origin itself is
    /// never inside another robot.) No division: this runs for every LED and nearby robot.
    bool hides(int k, Vec2 q, double qq, double owner) const {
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
    double owner_[kMaxOccluders]; // robot index as a double, to compare in the same lanes as positions
    std::uint8_t bins_[kBins][kPerBin];
    std::uint8_t everywhere_[kMaxOccluders];
    std::uint8_t binCount_[kBins] = {};
    int count_ = 0;
    int everywhereCount_ = 0;
    bool overflow_ = false;
    bool direct_ = false;
};
} // namespace

namespace {
/// The LEDs in range of one observer (at the origin), before occlusion: structure of arrays, so the
/// occlusion and weight loops below compile to packed arithmetic.
struct Candidates {
    static constexpr int kMax = 512; // 100 robots in range would be 300 LEDs, plus the walls'
    double x[kMax];
    double y[kMax];
    double qq[kMax];
    double owner[kMax];  // robot index, -1 for a wall block (a double so that every lane has one type)
    double weight[kMax]; // first 1 for a hidden LED and 0 for a seen one, then the seen LED's weight
    Colour colour[kMax];
    int count = 0;

    /// Appends the LED at q when it is within range (written either way: no branch on data).
    void add(Vec2 q, double q2, double range2, double min2, Colour c, double ownerIndex) {
        x[count] = q.x;
        y[count] = q.y;
        qq[count] = q2;
        owner[count] = ownerIndex;
        colour[count] = c;
        count += static_cast<int>((q2 <= range2) & (q2 >= min2));
    }
};
} // namespace

void OmnidirectionalCamera::capture(const RobotBody& self, std::span<const Neighbour> near,
                                    std::span<const RobotBody> robots, const Arena& arena,
                                    std::span<const Colour> blockColours, CameraSummary& summary,
                                    std::vector<CameraBlob>* blobs) const {
    static const double robotLedRange = horizontalRange(epuck::kLedHeight);
    static const double wallLedRange = horizontalRange(Arena::kLedHeight);
    constexpr double min2 = kMinimumDistance * kMinimumDistance;

    // 1. Every lit LED in range: the robots' ...
    Candidates c;
    const double robotRange2 = robotLedRange * robotLedRange;
    for (const Neighbour& n : near) {
        const RobotBody& other = robots[static_cast<std::size_t>(n.index)];
        if (n.distance > robotLedRange + epuck::kLedReach || other.led == Colour::Off ||
            c.count > Candidates::kMax - 3) {
            continue;
        }
        for (const Vec2& led : other.ledOffsets) {
            const Vec2 q = n.offset + led;
            c.add(q, q.squaredLength(), robotRange2, min2, other.led, n.index);
        }
    }
    // ... and the wall blocks': only on walls within range, and only those inside the stretch of wall that
    // the range circle cuts.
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
        for (auto it = first; it != leds.end() && it->along <= s0 + window && c.count < Candidates::kMax;
             ++it) {
            const Colour colour = blockColours[static_cast<std::size_t>(it->block)];
            const Vec2 q = it->position - self.position;
            c.add(q, colour == Colour::Off ? 1e9 : q.squaredLength(), wallRange2, min2, colour, -1.0);
        }
    }

    // 2. Occlusion by the robots near enough to stand in a line of sight: weight 0 for a hidden LED.
    OcclusionMap occlusion;
    for (const Neighbour& n : near) {
        if (n.distance < kRobotReach + epuck::kBodyRadius) {
            occlusion.add(n.index, n.offset, n.distance);
        }
    }
    occlusion.prepare();
    occlusion.markHidden(c.x, c.y, c.qq, c.owner, c.count, c.weight);

    // 3. Weights unit(q) / (d_cm + 1) of the LEDs seen, summed per colour in the world frame and turned
    // into the robot frame once per colour at the end.
    for (int i = 0; i < c.count; ++i) { // weight holds 1 for hidden, 0 for seen: no branch, packed
        const double d = std::sqrt(c.qq[i]);
        c.weight[i] = (1.0 - c.weight[i]) / (d * (100.0 * d + 1.0));
    }
    summary = CameraSummary{};
    for (int i = 0; i < c.count; ++i) {
        const auto k = static_cast<std::size_t>(c.colour[i]);
        const double w = c.weight[i];
        summary.count[k] += w > 0.0;
        summary.vector[k] += Vec2{c.x[i], c.y[i]} * w;
        if (blobs != nullptr && w > 0.0) {
            const double d = std::sqrt(c.qq[i]);
            blobs->push_back(
                {c.colour[i], d * 100.0, self.toLocalDirection(Vec2{c.x[i], c.y[i]} * (1.0 / d))});
        }
    }
    for (Vec2& v : summary.vector) {
        v = self.toLocalDirection(v);
    }
}

} // namespace dtf::sim
