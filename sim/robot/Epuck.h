// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Colour.h"
#include "sim/math/Vec2.h"

namespace dtf::sim {

/// Dimensions of the e-puck and its reference model RM3 (sim/README.md), in metres, seconds and kilograms.
namespace epuck {
inline constexpr double kBodyRadius = 0.035;
inline constexpr double kBodyHeight = 0.076;
/// The body as the reference simulator's 2-D physics has it (argos3-epuck's dynamics2d model): 0.4 kg,
/// with the moment of inertia its code computes (a disc "of radius" 2 r: four times a real disc's).
inline constexpr double kMass = 0.4;
inline constexpr double kMomentOfInertia = kMass * 0.5 * (2.0 * kBodyRadius) * (2.0 * kBodyRadius);
/// The wheels pull the body towards the commanded velocity with at most this force (N) and torque
/// (N m): a robot pushes others only as hard as this, and they resist as hard.
inline constexpr double kMaxDriveForce = 1.5;
inline constexpr double kMaxDriveTorque = 1.5;
/// Coulomb friction between two bodies (0.7 x 0.7) and between a body and a wall (0.7 x 0.1).
inline constexpr double kBodyFriction = 0.49;
inline constexpr double kWallFriction = 0.07;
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
