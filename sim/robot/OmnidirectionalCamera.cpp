// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/OmnidirectionalCamera.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <tuple>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dtf::sim {

namespace {
constexpr double kBodyRadius2 = epuck::kBodyRadius * epuck::kBodyRadius;

/// Room for n doubles per array, rounded to whole cache lines and kept off multiples of 4 KiB.
std::size_t strideFor(std::size_t n) {
    std::size_t stride = (n + 7) / 8 * 8;
    return stride % 512 == 0 ? stride + 8 : stride;
}
} // namespace

/// Step 2 and the weights of step 3 of capture(): weight[i] = 1 / (d (d_cm + 1)) for every LED i < count
/// that none of the occluders hides, 0 for a hidden one, for the unit vector q / d times 1 / (d_cm + 1).
///
/// The segment from the camera (origin) to an LED at q is hidden by a robot's disc when the disc holds q,
/// or when its centre projects inside the segment within a radius of it (the origin is never inside
/// another robot); an LED is never hidden by its own robot. LEDs go two at a time, each pair against
/// every occluder, with no branch on data: the counts are small (about 10 LEDs and 3 occluders for 20
/// robots in the paper's arena), so the LEDs are the outer loop and each pair keeps its mask in a register.
void OmnidirectionalCamera::weighSeenLeds(int count, std::size_t occluderCount) {
    const double* const x = leds_.data();
    const double* const y = x + stride_;
    const double* const qq = y + stride_;
    const double* const owner = qq + stride_;
    double* const weight = leds_.data() + 4 * stride_;
    const Occluder* const occluders = occluders_.data();
#if defined(__SSE2__)
    // Two lanes, the same operations in the same order as the scalar version below: the same bits.
    const __m128d zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0), hundred = _mm_set1_pd(100.0);
    const __m128d r2 = _mm_set1_pd(kBodyRadius2);
    for (int i = 0; i < count; i += 2) { // the arrays hold a pad lane when count is odd
        const __m128d px = _mm_loadu_pd(x + i), py = _mm_loadu_pd(y + i);
        const __m128d pq = _mm_loadu_pd(qq + i), po = _mm_loadu_pd(owner + i);
        const __m128d reach = _mm_mul_pd(r2, pq);
        __m128d hidden = zero;
        for (std::size_t k = 0; k < occluderCount; ++k) {
            const __m128d cx = _mm_set1_pd(occluders[k].x), cy = _mm_set1_pd(occluders[k].y);
            const __m128d ex = _mm_sub_pd(cx, px), ey = _mm_sub_pd(cy, py);
            const __m128d along = _mm_add_pd(_mm_mul_pd(cx, px), _mm_mul_pd(cy, py));
            const __m128d across = _mm_sub_pd(_mm_mul_pd(cx, py), _mm_mul_pd(cy, px));
            const __m128d inside = _mm_and_pd(_mm_and_pd(_mm_cmpge_pd(along, zero), _mm_cmple_pd(along, pq)),
                                              _mm_cmplt_pd(_mm_mul_pd(across, across), reach));
            const __m128d holds = _mm_cmplt_pd(_mm_add_pd(_mm_mul_pd(ex, ex), _mm_mul_pd(ey, ey)), r2);
            const __m128d other = _mm_cmpneq_pd(po, _mm_set1_pd(occluders[k].owner));
            hidden = _mm_or_pd(hidden, _mm_and_pd(_mm_or_pd(inside, holds), other));
        }
        const __m128d d = _mm_sqrt_pd(pq);
        const __m128d w = _mm_div_pd(one, _mm_mul_pd(d, _mm_add_pd(_mm_mul_pd(hundred, d), one)));
        _mm_storeu_pd(weight + i, _mm_andnot_pd(hidden, w));
    }
#else
    for (int i = 0; i < count; ++i) {
        bool hidden = false;
        for (std::size_t k = 0; k < occluderCount; ++k) {
            const Occluder& o = occluders[k];
            const double ex = o.x - x[i], ey = o.y - y[i];
            const double along = o.x * x[i] + o.y * y[i];
            const double across = o.x * y[i] - o.y * x[i];
            const bool inside = (along >= 0.0) & (along <= qq[i]) & (across * across < kBodyRadius2 * qq[i]);
            hidden |= (inside | (ex * ex + ey * ey < kBodyRadius2)) & (owner[i] != o.owner);
        }
        const double d = std::sqrt(qq[i]);
        weight[i] = hidden ? 0.0 : 1.0 / (d * (100.0 * d + 1.0));
    }
#endif
}

void OmnidirectionalCamera::capture(const RobotBody& self, std::span<const Neighbour> near,
                                    std::span<const RobotBody> robots, const Arena& arena,
                                    std::span<const Colour> blockColours, CameraSummary& summary,
                                    std::vector<CameraBlob>* blobs) {
    static const double robotLedRange = horizontalRange(epuck::kLedHeight);
    static const double wallLedRange = horizontalRange(Arena::kLedHeight);
    constexpr double min2 = kMinimumDistance * kMinimumDistance;
    const auto& walls = arena.walls();

    // Room for every robot LED and every wall LED, and a pad lane (weighSeenLeds goes two at a time).
    static_assert(std::tuple_size_v<decltype(WallBlock::leds)> == 2 &&
                  std::size(RobotBody{}.ledOffsets) == 3);
    if (const std::size_t need = 3 * near.size() + 2 * arena.blocks().size() + 2; need > stride_) {
        stride_ = strideFor(need);
        leds_.assign(5 * stride_, 0.0);
        ledColours_.assign(stride_, Colour::Off);
    }
    if (near.size() > occluders_.size()) {
        occluders_.resize(near.size());
    }
    double* const x = leds_.data();
    double* const y = x + stride_;
    double* const qq = y + stride_;
    double* const owner = qq + stride_;     // robot index, -1 for a wall block (a double: one type per lane)
    double* const weight = owner + stride_; // written by weighSeenLeds
    Colour* const colour = ledColours_.data();
    int count = 0;
    double farthest2 = 0.0;
    // Appends the LED at q when `seen` (within range); written either way, with no branch on data.
    const auto add = [&](Vec2 q, double q2, bool seen, Colour c, double ownerIndex) {
        x[count] = q.x;
        y[count] = q.y;
        qq[count] = q2;
        owner[count] = ownerIndex;
        colour[count] = c;
        farthest2 = seen ? std::max(farthest2, q2) : farthest2;
        count += static_cast<int>(seen);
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
            const double q2 = q.squaredLength();
            add(q, q2, (q2 <= robotRange2) & (q2 >= min2), other.led, n.index);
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
            const double q2 = c == Colour::Off ? 1e9 : q.squaredLength();
            add(q, q2, (q2 <= wallRange2) & (q2 >= min2), c, -1.0);
        }
    }
    summary.clear();
    if (count == 0) {
        return;
    }

    // 2. Occlusion by the robots near enough to stand in a line of sight, and the weights (weighSeenLeds).
    // A robot whose disc lies wholly beyond the farthest LED in range hides none of them (its centre is
    // then farther than that LED plus a radius), so only nearer ones are tested. Testing every robot
    // against every LED measured faster than sorting robots into angular bins first, for the 3 robots and
    // 10 LEDs typical of 20 robots in the paper's arena and for the 16 and 37 of 100 robots.
    // The pad lane (read when count is odd, never used) at a harmless place: no division by zero.
    x[count] = y[count] = 0.0;
    qq[count] = 1.0;
    owner[count] = -1.0;
    const double occluderReach = std::sqrt(farthest2) + epuck::kBodyRadius;
    std::size_t occluderCount = 0;
    for (const Neighbour& n : near) {
        occluders_[occluderCount] = {n.offset.x, n.offset.y, static_cast<double>(n.index)};
        occluderCount += static_cast<std::size_t>(n.distance < occluderReach);
    }
    weighSeenLeds(count, occluderCount);

    // 3. The weights summed per colour in the world frame, in LED order, and turned into the robot frame
    // once per colour at the end. A hidden LED (weight 0) adds nothing.
    for (int i = 0; i < count; ++i) {
        const double w = weight[i];
        if (w == 0.0) {
            continue;
        }
        const auto k = static_cast<std::size_t>(colour[i]);
        ++summary.count[k];
        summary.vector[k] += Vec2{x[i], y[i]} * w;
        if (blobs != nullptr) {
            const double d = std::sqrt(qq[i]);
            blobs->push_back({colour[i], d * 100.0, self.toLocalDirection(Vec2{x[i], y[i]} * (1.0 / d))});
        }
    }
    for (Vec2& v : summary.vector) {
        v = self.toLocalDirection(v);
    }
}

} // namespace dtf::sim
