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

/// The omnidirectional camera (automode-reference.md §3.7): sees every lit LED of other robots and of
/// wall blocks within 0.335 m (3-D distance from the camera, 12.2 cm high), unless another robot's body
/// is in the line of sight; LEDs closer than 6 cm are dropped, as the modules drop them.
///
/// Line of sight is tested in the plane against the discs of robots other than the observer and the
/// LED's owner: LEDs sit on the rim of their own robot and are visible all around it.
class OmnidirectionalCamera {
public:
    static constexpr double kHeight = 0.122;
    static constexpr double kRange = 0.335;
    static constexpr double kMinimumDistance = 0.06;
    /// Beyond this centre-to-centre distance no LED of another robot can be seen.
    static constexpr double kRobotReach = kRange + epuck::kLedReach;

    /// Sums what `self` sees into summary and, when blobs is not null, appends every blob to it.
    /// `near` must hold every robot within kRobotReach; blockColours the current colour of each block.
    /// Not const: it works in scratch space kept from call to call (one camera per simulation thread).
    void capture(const RobotBody& self, std::span<const Neighbour> near, std::span<const RobotBody> robots,
                 const Arena& arena, std::span<const Colour> blockColours, CameraSummary& summary,
                 std::vector<CameraBlob>* blobs);

    /// Largest horizontal distance at which an LED at the given height is seen.
    static double horizontalRange(double ledHeight) {
        const double dz = kHeight - ledHeight;
        return std::sqrt(kRange * kRange - dz * dz);
    }

private:
    struct Occluder {
        double x, y;  ///< centre, relative to the camera
        double owner; ///< robot index, as the LEDs' owner lane holds it
    };

    void weighSeenLeds(int count, std::size_t occluderCount);

    // Scratch space, kept from call to call. The LEDs in range are packed arrays (x, y, |q|^2, owner, weight,
    // `stride_` doubles apart, with room for a pad lane) for the two-lane arithmetic of weighSeenLeds.
    std::vector<double> leds_;
    std::vector<Colour> ledColours_;
    std::vector<Occluder> occluders_;
    std::size_t stride_ = 0;
};

} // namespace dtf::sim
