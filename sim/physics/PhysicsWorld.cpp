// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/physics/PhysicsWorld.h"

#include <box2d/b2_timer.h>
#include <box2d/box2d.h>

#include <cmath>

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
    world_->SetAllowSleeping(false);
    world_->SetContinuousPhysics(false); // 1.2 cm per step at most: no tunnelling through 3.5-cm bodies

    b2BodyDef wallDef;
    wallDef.type = b2_staticBody;
    b2Body* walls = world_->CreateBody(&wallDef);
    // Two-sided edges: Box2D 2.4's chain shapes collide on one side only, and a loop wound
    // counter-clockwise lets robots out through the walls.
    const auto& vertices = arena.vertices();
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        b2EdgeShape edge;
        edge.SetTwoSided(toBox2d(vertices[i]), toBox2d(vertices[(i + 1) % vertices.size()]));
        b2FixtureDef wallFixture;
        wallFixture.shape = &edge;
        wallFixture.friction = 0.0f;
        walls->CreateFixture(&wallFixture);
    }

    b2CircleShape disc;
    disc.m_radius = static_cast<float>(robotRadius * S);
    b2FixtureDef robotFixture;
    robotFixture.shape = &disc;
    robotFixture.density = 1.0f;
    robotFixture.friction = 0.0f; // robots slide along each other and the walls, as in ARGoS's 2-D engine
    robotFixture.restitution = 0.0f;
    bodies_.reserve(static_cast<std::size_t>(robotCount));
    for (int i = 0; i < robotCount; ++i) {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position = toBox2d({0.0, 0.0});
        def.userData.pointer = static_cast<uintptr_t>(i);
        b2Body* body = world_->CreateBody(&def);
        body->CreateFixture(&robotFixture);
        bodies_.push_back(body);
    }
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::setPose(int robot, Vec2 position, double heading) {
    b2Body* b = bodies_[static_cast<std::size_t>(robot)];
    b->SetTransform(toBox2d(position), static_cast<float>(heading));
    b->SetLinearVelocity({0.0f, 0.0f});
    b->SetAngularVelocity(0.0f);
}

void PhysicsWorld::setVelocity(int robot, Vec2 velocity, double angularVelocity) {
    b2Body* b = bodies_[static_cast<std::size_t>(robot)];
    b->SetLinearVelocity({static_cast<float>(velocity.x * S), static_cast<float>(velocity.y * S)});
    b->SetAngularVelocity(static_cast<float>(angularVelocity));
}

void PhysicsWorld::step(double dt) {
    const float h = static_cast<float>(dt / settings_.substeps);
    for (int i = 0; i < settings_.substeps; ++i) {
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
