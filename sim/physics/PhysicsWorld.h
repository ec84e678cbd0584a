// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Arena.h"
#include "sim/math/Vec2.h"

#include <memory>
#include <vector>

class b2World;
class b2Body;

namespace dtf::sim {

/// How the physics engine steps.
struct PhysicsSettings {
    int velocityIterations = 4;
    int positionIterations = 2;
    /// Box2D steps per 100-ms control step.
    int substeps = 1;
};

/// The robots as rigid discs in a Box2D world with the arena's walls, driven by the velocities that the
/// simulation derives from their wheel speeds.
///
/// Box2D's tolerances are absolute (5 mm linear slop) and too coarse for 3.5-cm robots, so the world is
/// scaled: one Box2D unit is 0.1 m. Nothing outside this class sees Box2D or the scale.
class PhysicsWorld {
public:
    static constexpr double kUnitsPerMetre = 10.0;

    PhysicsWorld(const Arena& arena, int robotCount, double robotRadius, PhysicsSettings settings);
    ~PhysicsWorld();
    PhysicsWorld(const PhysicsWorld&) = delete;
    PhysicsWorld& operator=(const PhysicsWorld&) = delete;

    int robotCount() const { return static_cast<int>(bodies_.size()); }
    void setPose(int robot, Vec2 position, double heading);
    /// Linear velocity (m/s, world frame) and angular velocity (rad/s) for the next step.
    void setVelocity(int robot, Vec2 velocity, double angularVelocity);
    /// Advances by dt seconds (split into the configured substeps).
    void step(double dt);

    Vec2 position(int robot) const;
    double heading(int robot) const;
    /// Cosine and sine of the heading, as Box2D keeps them (saves a sincos per robot and step).
    Vec2 headingDirection(int robot) const;
    /// What Box2D's own profile says the last step took: 0, since its timers are replaced (see the .cpp).
    double box2dProfiledMilliseconds() const;

private:
    std::unique_ptr<b2World> world_;
    std::vector<b2Body*> bodies_;
    PhysicsSettings settings_;
};

} // namespace dtf::sim
