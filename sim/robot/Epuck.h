// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Colour.h"
#include "sim/math/Vec2.h"

namespace dtf::sim {

/// Dimensions of the e-puck and its reference model RM3 (automode-reference.md §3), in metres and seconds.
namespace epuck {
inline constexpr double kBodyRadius = 0.035;
inline constexpr double kWheelDistance = 0.053;
/// RM3's maximum wheel speed, 12 cm/s.
inline constexpr double kMaxWheelSpeed = 0.12;
/// The three RGB LEDs in the robot frame, and their height.
inline constexpr Vec2 kLedPositions[3] = {{0.018, 0.0312}, {0.018, -0.0312}, {-0.036, 0.0}};
inline constexpr double kLedHeight = 0.0765;
/// Largest distance of an LED from the robot centre (for range pre-filters).
inline constexpr double kLedReach = 0.0361;
} // namespace epuck

/// Where a robot is and what it shows, as the sensors of the others see it.
struct RobotBody {
    Vec2 position;
    double heading = 0.0; ///< radians, counter-clockwise, 0 = +x
    double cosHeading = 1.0;
    double sinHeading = 0.0;
    Colour led = Colour::Off;
    /// The three LEDs relative to the centre, world frame (kept with the heading: every camera uses them).
    Vec2 ledOffsets[3] = {epuck::kLedPositions[0], epuck::kLedPositions[1], epuck::kLedPositions[2]};

    void setHeading(double h);
    /// Sets the heading with its cosine and sine already known.
    void setHeading(double h, double c, double s);
    /// A point given in this robot's frame, in world coordinates.
    Vec2 toWorld(Vec2 local) const { return position + local.rotated(cosHeading, sinHeading); }
    /// A world direction expressed in this robot's frame.
    Vec2 toLocalDirection(Vec2 world) const { return world.rotated(cosHeading, -sinHeading); }
};

/// Another robot near a given one: its index, offset (other minus self, world frame) and distance.
struct Neighbour {
    int index = 0;
    Vec2 offset;
    double distance = 0.0;
};

inline void RobotBody::setHeading(double h) {
    setHeading(h, std::cos(h), std::sin(h));
}

inline void RobotBody::setHeading(double h, double c, double s) {
    constexpr double pi = 3.14159265358979323846;
    heading = (h > pi || h < -pi) ? normalizeAngle(h) : h;
    cosHeading = c;
    sinHeading = s;
    for (int i = 0; i < 3; ++i) {
        ledOffsets[i] = epuck::kLedPositions[i].rotated(cosHeading, sinHeading);
    }
}

} // namespace dtf::sim
