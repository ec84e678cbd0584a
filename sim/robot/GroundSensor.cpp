// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/GroundSensor.h"

#include <algorithm>

namespace dtf::sim {

void GroundSensor::read(const RobotBody& self, const Arena& arena, RandomGenerator& rng, Readings& out) const {
    for (int i = 0; i < kCount; ++i) {
        double v = arena.floorGrey(self.toWorld(kPositions[i]));
        if (noise_ > 0.0) {
            v += rng.uniform(-noise_, noise_);
        }
        out[i] = std::clamp(v, 0.0, 1.0);
    }
}

} // namespace dtf::sim
