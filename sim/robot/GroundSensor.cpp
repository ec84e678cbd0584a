// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/GroundSensor.h"

#include <algorithm>

namespace dtf::sim {

void GroundSensor::read(const RobotBody& self, const Arena& arena, base::RandomGenerator& rng,
                        Readings& out) const {
    for (int i = 0; i < kCount; ++i) {
        out[i] = arena.floorGrey(self.toWorld(kPositions[i]));
    }
    if (noise_ > 0.0) {
        double u[4];
        rng.uniformPair(u[0], u[1]);
        rng.uniformPair(u[2], u[3]); // the fourth is not used: one draw more keeps the code simple
        for (int i = 0; i < kCount; ++i) {
            out[i] = clamp01(out[i] + noise_ * (2.0 * u[i] - 1.0));
        }
    }
}

} // namespace dtf::sim
