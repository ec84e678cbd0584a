// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/RangeAndBearing.h"

#include <cmath>

namespace dtf::sim {

RangeAndBearing::RangeAndBearing(double range, double lossProbability, bool occlusion)
    : range_(range), loss_(lossProbability), occlusion_(occlusion) {
    const double keep = 1.0 - lossProbability;
    // Compare raw bits against a threshold: one draw per packet, no conversion to double.
    keepThreshold_ = keep >= 1.0   ? ~std::uint64_t{0}
                     : keep <= 0.0 ? 0
                                   : static_cast<std::uint64_t>(std::ldexp(keep, 64));
}

bool RangeAndBearing::occluded(const Neighbour& sender, std::span<const Neighbour> near) {
    // The reference casts a ray from the sender's board to the receiver's (both 5.2 cm high, below the
    // 7.6-cm top of every body, so any body in between is hit) and delivers the packet only when the
    // first body it enters is the receiver's. In the receiver's frame: the ray starts at the sender's
    // offset o and runs towards the origin; it enters the receiver's disc after d - r. A body whose disc
    // holds the ray's start is not hit (a ray leaving a shape does not enter it), as in Chipmunk.
    constexpr double r = epuck::kBodyRadius;
    const Vec2 o = sender.offset;
    const double d = sender.distance;
    const Vec2 u = o * (-1.0 / d);
    const double reach = d - r;
    for (const Neighbour& k : near) {
        if (k.index == sender.index || k.distance >= d) {
            continue; // a body farther from the receiver than the sender is entered after the receiver's
        }
        const Vec2 f = o - k.offset; // ray start relative to the body's centre
        const double c = f.squaredLength() - r * r;
        const double b = f.dot(u);
        if (c <= 0.0 || b >= 0.0) {
            continue;
        }
        const double disc = b * b - c;
        if (disc < 0.0) {
            continue;
        }
        if (-b - std::sqrt(disc) < reach) {
            return true;
        }
    }
    return false;
}

void RangeAndBearing::receive(const RobotBody& self, std::span<const Neighbour> near,
                              base::RandomGenerator& rng, std::vector<RabPacket>& out) const {
    // Loss is drawn first for every sender in range (it is independent of occlusion, so the order of the
    // two tests changes no distribution), and only the few packets that survive it are traced.
    for (const Neighbour& n : near) {
        if (n.distance > range_) {
            continue;
        }
        if (keepThreshold_ != ~std::uint64_t{0} && rng.next() >= keepThreshold_) {
            continue;
        }
        if (occlusion_ && occluded(n, near)) {
            continue;
        }
        const Vec2 local = self.toLocalDirection(n.offset) * (1.0 / n.distance);
        out.push_back({n.index, n.distance * 100.0 - 2.0 * epuck::kBodyRadius * 100.0, local});
    }
}

} // namespace dtf::sim
