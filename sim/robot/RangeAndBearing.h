// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/RandomGenerator.h"
#include "sim/robot/Epuck.h"

#include <cmath>
#include <span>
#include <vector>

namespace dtf::sim {

/// One message received by the range-and-bearing board, as the reference reports it.
struct RabPacket {
    int sender = 0; ///< The sender's robot index (byte 0 of its payload).
    double rangeCm =
        0.0;        ///< Centre distance in cm minus 7 cm (two body radii), as the e-puck sensor reports.
    Vec2 direction; ///< Unit vector towards the sender, receiver's frame (what the modules sum).

    /// Direction of the sender in the receiver's frame, [-pi, pi], as the reference reports it.
    double bearing() const { return std::atan2(direction.y, direction.x); }
};

/// The range-and-bearing board: every robot broadcasts each step; a robot within range is heard unless its
/// packet is lost (independently per packet) or another robot's body stands in the line of sight between
/// the two boards (sim/README.md, "Range and bearing").
class RangeAndBearing {
public:
    static constexpr double kDefaultRange = 0.5;
    static constexpr double kDefaultLossProbability = 0.85;

    /// occlusion: whether bodies block the line of sight (on in the reference; off only for tests).
    explicit RangeAndBearing(double range = kDefaultRange, double lossProbability = kDefaultLossProbability,
                             bool occlusion = true);

    double range() const { return range_; }
    double lossProbability() const { return loss_; }
    bool occlusion() const { return occlusion_; }

    /// Whether a body of `near` (the receiver's neighbours) hides `sender` (one of them) from the receiver.
    static bool occluded(const Neighbour& sender, std::span<const Neighbour> near);

    /// The packets `self` receives this step from the robots in `near` (in their order), appended to out.
    void receive(const RobotBody& self, std::span<const Neighbour> near, base::RandomGenerator& rng,
                 std::vector<RabPacket>& out) const;

private:
    double range_;
    double loss_;
    bool occlusion_;
    std::uint64_t keepThreshold_; // a packet is kept when 64 random bits fall below this
};

} // namespace dtf::sim
