// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Arena.h"
#include "sim/robot/Epuck.h"

#include <array>
#include <cmath>
#include <span>
#include <vector>

namespace dtf::sim {

/// One lit LED seen by the camera.
struct CameraBlob {
    Colour colour = Colour::Off;
    double distanceCm = 0.0; ///< Horizontal distance from the camera, cm (as the reference reports).
    Vec2 direction;          ///< Unit vector towards the LED, robot frame.

    double angle() const { return std::atan2(direction.y, direction.x); }
};

/// What the modules need of the camera: per colour code, how many blobs (at 6 cm or more) and the sum of
/// (1 / (d_cm + 1), blob angle) over them, robot frame.
struct CameraSummary {
    std::array<int, kColourCount> count{};
    std::array<Vec2, kColourCount> vector{};

    /// All zero. (Not `= CameraSummary{}`: GCC makes that a `rep stos`, whose start-up alone cost 2 % of a
    /// simulation on this machine; this is nine packed stores.)
    void clear() {
        count.fill(0);
        for (Vec2& v : vector) {
            v = Vec2{};
        }
    }
};

/// The omnidirectional camera (sim/README.md, "Camera"), as the reference simulates it:
///
/// - it sees every lit LED of other robots and of wall blocks whose horizontal offset from the camera lies
///   in a square of half-side kHalfRange = 12.2 cm x tan 70 deg, with sides along the world's axes (the
///   reference's box query: up to 47 cm away along a diagonal);
/// - a body hides an LED only where the line of sight enters the body's disc below its top (7.6 cm): the
///   camera is at 12.2 cm and robot LEDs at 7.65 cm, so no robot ever hides another's LEDs; wall LEDs are
///   at 6.7 cm, so a robot hides one only when the line enters it in the last 16 % of its length, near
///   the LED;
/// - LEDs closer than 6 cm are dropped, as every module drops them.
class OmnidirectionalCamera {
public:
    static constexpr double kHeight = 0.122;
    /// Half the side of the square seen on the ground: 0.122 tan(70 deg).
    static constexpr double kHalfRange = 0.33519;
    static constexpr double kMinimumDistance = 0.06;
    /// Half the square's diagonal: the farthest any seen LED can be.
    static constexpr double kLongestSight = kHalfRange * 1.41421357;
    /// Beyond this centre-to-centre distance no LED of another robot can be seen (the square's corner).
    static constexpr double kRobotReach = kLongestSight + epuck::kLedReach;

    /// Sums what `self` sees into summary and, when blobs is not null, appends every blob to it.
    /// `near` must hold every robot within kRobotReach; blockColours the current colour of each block.
    /// Not const: it works in scratch space kept from call to call (one camera per simulation thread).
    void capture(const RobotBody& self, std::span<const Neighbour> near, std::span<const RobotBody> robots,
                 const Arena& arena, std::span<const Colour> blockColours, CameraSummary& summary,
                 std::vector<CameraBlob>* blobs);

    /// Whether a robot at `occluder` (relative to the camera) hides a wall LED at `led` (relative too).
    static bool hidesWallLed(Vec2 occluder, Vec2 led);

private:
    std::vector<Vec2> occluders_; // scratch: the neighbours near the wall being looked at
};

} // namespace dtf::sim
