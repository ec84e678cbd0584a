// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/RandomGenerator.h"
#include "sim/arena/Arena.h"
#include "sim/robot/Epuck.h"

#include <array>

namespace dtf::sim {

/// The three ground sensors under the front of the e-puck (docs/model.md, "Ground"): each reads the
/// floor's grey level under it plus uniform noise, clamped to [0, 1].
class GroundSensor {
public:
    static constexpr int kCount = 3;
    /// Sensor positions in the robot frame.
    static constexpr Vec2 kPositions[kCount] = {{0.03, -0.009}, {0.03, 0.0}, {0.03, 0.009}};

    using Readings = std::array<double, kCount>;

    explicit GroundSensor(double noiseLevel = 0.05) : noise_(noiseLevel) {}

    void read(const RobotBody& self, const Arena& arena, base::RandomGenerator& rng, Readings& out) const;

private:
    double noise_;
};

} // namespace dtf::sim
