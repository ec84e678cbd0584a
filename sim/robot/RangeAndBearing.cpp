// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/RangeAndBearing.h"

#include <cmath>

namespace dtf::sim {

RangeAndBearing::RangeAndBearing(double range, double lossProbability)
    : range_(range), loss_(lossProbability) {
    const double keep = 1.0 - lossProbability;
    // Compare raw bits against a threshold: one draw per packet, no conversion to double.
    keepThreshold_ = keep >= 1.0   ? ~std::uint64_t{0}
                     : keep <= 0.0 ? 0
                                   : static_cast<std::uint64_t>(std::ldexp(keep, 64));
}

void RangeAndBearing::receive(const RobotBody& self, std::span<const Neighbour> near, RandomGenerator& rng,
                              std::vector<RabPacket>& out) const {
    for (const Neighbour& n : near) {
        if (n.distance > range_) {
            continue;
        }
        if (keepThreshold_ != ~std::uint64_t{0} && rng.next() >= keepThreshold_) {
            continue;
        }
        const Vec2 local = self.toLocalDirection(n.offset) * (1.0 / n.distance);
        out.push_back({n.index, n.distance * 100.0 - 2.0 * epuck::kBodyRadius * 100.0, local});
    }
}

} // namespace dtf::sim
