// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/physics/PhysicsWorld.h"

#include "sim/robot/Epuck.h"

#include <box2d/b2_timer.h>
#include <box2d/box2d.h>

#include <cmath>
#include <stdexcept>

// Box2D 2.4 times every world step and every island into b2World::GetProfile(), unconditionally: about 7
// clock reads per island, and a robot touching nothing is an island of its own. For 20 robots that is
// 148 reads per step, 4.4 us on this machine: as much as the stepping itself (Box2D 3 users report the
// same kind of cost, erincatto/box2d#1008). Nothing here reads the profile, so these definitions replace
// the library's timer. This rests on ELF symbol interposition: Debian's libbox2d 2.4.1 calls b2Timer
// through its PLT, so the executable's definitions are the ones bound (a library linked with
// -Bsymbolic-functions would keep its own, and tst_motion would say so). Formally a second definition
// of a library's function; on other platforms the library keeps its timer.
#if defined(__linux__)
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {
}
void b2Timer::Reset() {
}
float b2Timer::GetMilliseconds() const {
    return 0.0f;
}
#endif

namespace dtf::sim {

namespace {
constexpr double S = PhysicsWorld::kUnitsPerMetre;
b2Vec2 toBox2d(Vec2 p) {
    return {static_cast<float>(p.x * S), static_cast<float>(p.y * S)};
}
} // namespace

PhysicsWorld::PhysicsWorld(const Arena& arena, int robotCount, double robotRadius, PhysicsSettings settings)
    : world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))), settings_(settings) {
    if (settings_.substeps < 1 || settings_.velocityIterations < 1 || settings_.positionIterations < 0) {
        throw std::invalid_argument("physics: at least one step and one velocity iteration per step");
    }
    world_->SetAllowSleeping(false);
    world_->SetContinuousPhysics(false); // 2.4 mm per step at most: no tunnelling through 3.5-cm bodies

    // Box2D mixes the friction of two fixtures as the square root of their product, the reference's engine
    // (Chipmunk) as the product: these give the reference's pairs, 0.49 between bodies and 0.07 with a wall.
    const float bodyFriction = static_cast<float>(epuck::kBodyFriction);
    const float wallFriction =
        static_cast<float>(epuck::kWallFriction * epuck::kWallFriction / epuck::kBodyFriction);

    b2BodyDef wallDef;
    wallDef.type = b2_staticBody;
    b2Body* walls = world_->CreateBody(&wallDef);
    // Two-sided edges: Box2D 2.4's chain shapes collide on one side only, and a loop wound
    // counter-clockwise lets robots out through the walls. An edge has a skin of b2_polygonRadius (1 mm at
    // this scale), so each lies that far behind the inner face it stands for.
    const auto& inner = arena.innerVertices();
    const auto& faces = arena.walls();
    const std::size_t n = inner.size();
    const double skin = b2_polygonRadius / S;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 back = faces[i].inwardNormal * -skin;
        // Lengthened along the face by the skin too, so neighbouring edges still meet at the corners.
        const Vec2 along = (faces[i].b - faces[i].a) * (skin / (faces[i].b - faces[i].a).length());
        b2EdgeShape edge;
        edge.SetTwoSided(toBox2d(inner[i] + back - along), toBox2d(inner[(i + 1) % n] + back + along));
        b2FixtureDef wallFixture;
        wallFixture.shape = &edge;
        wallFixture.friction = wallFriction;
        walls->CreateFixture(&wallFixture);
    }

    b2CircleShape disc;
    disc.m_radius = static_cast<float>(robotRadius * S);
    b2FixtureDef robotFixture;
    robotFixture.shape = &disc;
    robotFixture.density = 1.0f;
    robotFixture.friction = bodyFriction;
    robotFixture.restitution = 0.0f;
    b2MassData mass;
    mass.mass = static_cast<float>(epuck::kMass);
    mass.center = {0.0f, 0.0f};
    mass.I = static_cast<float>(epuck::kMomentOfInertia * S * S);
    bodies_.reserve(static_cast<std::size_t>(robotCount));
    b2BodyDef groundDef;
    groundDef.type = b2_staticBody;
    b2Body* ground = world_->CreateBody(&groundDef);
    for (int i = 0; i < robotCount; ++i) {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position = toBox2d({0.0, 0.0});
        def.userData.pointer = static_cast<uintptr_t>(i);
        b2Body* body = world_->CreateBody(&def);
        body->CreateFixture(&robotFixture);
        body->SetMassData(&mass);
        bodies_.push_back(body);
        // The wheels: a motor joint to a shapeless ground body, which drives the robot's velocity towards the
        // commanded one with a bounded force and torque, solved together with the contacts (the reference's
        // pivot and gear joints to a driven body). It corrects velocities only: see step().
        b2MotorJointDef joint;
        joint.bodyA = ground;
        joint.bodyB = body;
        joint.linearOffset = {0.0f, 0.0f};
        joint.angularOffset = 0.0f;
        joint.maxForce = static_cast<float>(epuck::kMaxDriveForce * S);
        joint.maxTorque = static_cast<float>(epuck::kMaxDriveTorque * S * S);
        joint.correctionFactor = 1.0f;
        drives_.push_back(static_cast<b2MotorJoint*>(world_->CreateJoint(&joint)));
    }
    commands_.resize(bodies_.size());
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::setPose(int robot, Vec2 position, double heading) {
    b2Body* b = bodies_[static_cast<std::size_t>(robot)];
    b->SetTransform(toBox2d(position), static_cast<float>(heading));
    b->SetLinearVelocity({0.0f, 0.0f});
    b->SetAngularVelocity(0.0f);
    commands_[static_cast<std::size_t>(robot)] = {};
}

void PhysicsWorld::setVelocity(int robot, Vec2 velocity, double angularVelocity) {
    commands_[static_cast<std::size_t>(robot)] = {static_cast<float>(velocity.x * S),
                                                  static_cast<float>(velocity.y * S),
                                                  static_cast<float>(angularVelocity)};
}

void PhysicsWorld::step(double dt) {
    const float h = static_cast<float>(dt / settings_.substeps);
    for (int i = 0; i < settings_.substeps; ++i) {
        // A motor joint aims at a pose: velocity error + (pose error) / h. Aiming each step at the pose one
        // step of the commanded velocity ahead makes that exactly "reach the commanded velocity", with no
        // pull back to any earlier path (as the reference's joints, which have no position correction).
        for (std::size_t k = 0; k < bodies_.size(); ++k) {
            const b2Body* b = bodies_[k];
            const Command& c = commands_[k];
            drives_[k]->SetLinearOffset(b->GetPosition() + h * b2Vec2(c.vx, c.vy));
            drives_[k]->SetAngularOffset(b->GetAngle() + h * c.w);
        }
        world_->Step(h, settings_.velocityIterations, settings_.positionIterations);
    }
}

Vec2 PhysicsWorld::position(int robot) const {
    const b2Vec2 p = bodies_[static_cast<std::size_t>(robot)]->GetPosition();
    return {p.x / S, p.y / S};
}

Vec2 PhysicsWorld::headingDirection(int robot) const {
    const b2Rot& q = bodies_[static_cast<std::size_t>(robot)]->GetTransform().q;
    return {q.c, q.s};
}

double PhysicsWorld::box2dProfiledMilliseconds() const {
    return world_->GetProfile().step;
}

double PhysicsWorld::heading(int robot) const {
    return bodies_[static_cast<std::size_t>(robot)]->GetAngle();
}

} // namespace dtf::sim
