// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/math/Vec2.h"

namespace dtf::sim {

/// The motion of a robot that touches nothing, under its wheels' bounded drive.
///
/// The drive (PhysicsWorld) changes a body's velocity towards the commanded one by at most
/// maxSpeedChange per sub-step (force bound / mass x sub-step) and its angular velocity by at most
/// maxTurnRateChange (torque bound / moment of inertia x sub-step); then the body moves on at its new
/// velocities for the sub-step. With no contact, that is all that happens to it: this is what Box2D's
/// motor joint computes for a body alone in its island, in closed form, so a robot that nothing can reach
/// in the coming step need not be handed to the solver (PhysicsWorld::step says when that is).
struct FreeMotion {
    double maxSpeedChange = 0.0;    ///< per sub-step, in the caller's length unit per second
    double maxTurnRateChange = 0.0; ///< per sub-step, rad/s

    struct State {
        Vec2 position;
        double angle = 0.0;
        Vec2 velocity;
        double angularVelocity = 0.0;
    };

    /// Advances s by `substeps` sub-steps of h seconds towards the commanded velocities.
    void advance(State& s, Vec2 velocity, double angularVelocity, double h, int substeps) const;
};

} // namespace dtf::sim
