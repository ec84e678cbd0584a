// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Arena.h"
#include "sim/math/Vec2.h"
#include "sim/physics/FreeMotion.h"

#include <memory>
#include <vector>

class b2World;
class b2Body;
class b2MotorJoint;

namespace dtf::sim {

/// How the physics engine steps (sim/README.md, "Physics", says why these values).
struct PhysicsSettings {
    /// Box2D steps per 100-ms control step: 5 of 20 ms.
    int substeps = 5;
    int velocityIterations = 4;
    /// Overlaps beyond Box2D's slop (0.5 mm here) are pushed apart by one position iteration per step.
    int positionIterations = 1;
    /// Robots that nothing can reach in the coming step move by FreeMotion instead of the solver (the
    /// same motion: tst_motion compares them); off steps every robot in Box2D.
    bool freeMotion = true;
    /// Fewer Box2D sub-steps (down to one) in steps where no pair can meet fast (PhysicsWorld::plan);
    /// off takes `substeps` always.
    bool adaptiveSubsteps = true;
};

/// The robots as rigid discs in a Box2D world with the arena's walls (their inner faces), driven as the
/// reference simulator drives them: each robot's wheels pull its body towards the commanded velocity
/// with a force and torque that are bounded (epuck::kMaxDriveForce), so the body keeps its momentum,
/// pushes others weakly and is pushed weakly; bodies rub with friction.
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
    /// The velocity the wheels command for the next step: linear (m/s, world frame) and angular (rad/s).
    void setVelocity(int robot, Vec2 velocity, double angularVelocity);
    /// Advances by dt seconds (split into the configured substeps).
    void step(double dt);

    Vec2 position(int robot) const;
    double heading(int robot) const;
    /// Cosine and sine of the heading, as Box2D keeps them (saves a sincos per robot and step).
    Vec2 headingDirection(int robot) const;
    /// What Box2D's own profile says the last step took: 0, since its timers are replaced (see the .cpp).
    double box2dProfiledMilliseconds() const;
    /// Robot steps taken by FreeMotion so far, and contacts met by a robot judged out of reach (found as
    /// an overlap after its free step: never, if the bound in plan() holds; tests check it stays 0).
    long long freeRobotSteps() const { return freeRobotSteps_; }
    long long missedContacts() const { return missedContacts_; }
    /// Box2D sub-steps taken in the last step.
    int lastSubsteps() const { return substeps_; }

private:
    std::unique_ptr<b2World> world_;
    std::vector<b2Body*> bodies_;
    std::vector<b2MotorJoint*> drives_; // one per robot, to the ground
    struct Command {
        float vx = 0.0f, vy = 0.0f, w = 0.0f; // Box2D units
    };
    std::vector<Command> commands_;
    PhysicsSettings settings_;

    /// Marks free_ the robots no body or wall can touch within dt, and sets the sub-steps the others need.
    void plan(double dt);
    std::vector<Vec2> at_, now_, commanded_; // per robot, m and m/s: plan()'s scratch
    struct Near {
        std::size_t i, j; // robots (j = i for a wall)
        double gap;       // m between the surfaces
        Vec2 u;           // unit vector from robot i towards the other (the wall: its outward normal)
    };
    std::vector<Near> nearWalls_, nearPairs_; // plan()'s scratch: what can be touched in this step
    int substeps_ = 1;
    std::vector<Wall> walls_;
    double robotRadius_ = 0.0;
    std::vector<char> free_;                    // this step: moved by FreeMotion, disabled in Box2D
    std::vector<char> wasFree_;                 // the same, last step
    std::vector<FreeMotion::State> freeStates_; // their poses and velocities (Box2D units) while free
    std::vector<Vec2> freeDirections_;          // cosine and sine of their headings
    long long freeRobotSteps_ = 0;
    long long missedContacts_ = 0;
};

} // namespace dtf::sim
