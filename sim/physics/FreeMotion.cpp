// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/physics/FreeMotion.h"

#include <algorithm>
#include <cmath>

namespace dtf::sim {

void FreeMotion::advance(State& s, Vec2 velocity, double angularVelocity, double h, int substeps) const {
    for (int k = 0; k < substeps; ++k) {
        const Vec2 dv = velocity - s.velocity;
        const double change = dv.length();
        s.velocity = change > maxSpeedChange ? s.velocity + dv * (maxSpeedChange / change) : velocity;
        s.angularVelocity +=
            std::clamp(angularVelocity - s.angularVelocity, -maxTurnRateChange, maxTurnRateChange);
        s.position = s.position + s.velocity * h;
        s.angle += s.angularVelocity * h;
    }
}

} // namespace dtf::sim
