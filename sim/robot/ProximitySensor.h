// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/RandomGenerator.h"
#include "sim/arena/Arena.h"
#include "sim/robot/Epuck.h"

#include <array>
#include <span>
#include <vector>

namespace dtf::sim {

/// The e-puck's eight infrared proximity sensors (sim/README.md, "Proximity").
///
/// Each sensor casts a 5 cm ray outwards from a ring of radius 3.6 cm around the centre and maps the
/// distance x of the nearest wall or robot along it to 298.701 x^2 - 36.8961 x + 1.08212, clamped to
/// [0, 1] (0 with no hit), plus uniform noise. As in the reference simulator, ray i is cast at
/// 11.25 + 45 i degrees while RM3 reports reading i at the angles of angles() (17, 50, 90, 150, 210,
/// 270, 310, 343 degrees); a ray sees a shape only where it enters it, not one it starts inside.
class ProximitySensor {
public:
    static constexpr int kCount = 8;
    static constexpr double kRingRadius = 0.036;
    static constexpr double kRayLength = 0.05;
    /// Beyond this centre-to-centre distance another robot cannot be seen.
    static constexpr double kRobotReach = kRingRadius + kRayLength + epuck::kBodyRadius;
    /// The sensor angles as RM3 reports them, radians, robot frame.
    static const std::array<double, kCount>& angles();
    /// Unit vectors at those angles.
    static const std::array<Vec2, kCount>& directions();
    /// Unit vectors of the directions in which the rays are cast, robot frame.
    static const std::array<Vec2, kCount>& rayDirections();

    using Readings = std::array<double, kCount>;

    /// noiseLevel: half-width of the additive uniform noise (0.05 in the reference).
    explicit ProximitySensor(double noiseLevel = 0.05) : noise_(noiseLevel) {}

    /// The reading for a hit at x metres along the ray (x in [0, 0.05]).
    static double valueAtDistance(double x);

    /// Reads the sensors of `self`; `near` must hold every robot within kRobotReach.
    void read(const RobotBody& self, std::span<const Neighbour> near, const Arena& arena,
              base::RandomGenerator& rng, Readings& out) const;

private:
    static void castRays(const RobotBody& self, std::span<const Neighbour> near,
                         const std::vector<Wall>& walls, Readings& out);

    double noise_;
};

} // namespace dtf::sim
