// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/physics/PhysicsWorld.h"

#include "sim/robot/Epuck.h"

#include <box2d/b2_timer.h>
#include <box2d/box2d.h>

#include <algorithm>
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
    : world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))), settings_(settings), walls_(arena.walls()),
      robotRadius_(robotRadius) {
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
    free_.assign(bodies_.size(), 0);
    at_.resize(bodies_.size());
    now_.resize(bodies_.size());
    commanded_.resize(bodies_.size());
    freeStates_.resize(bodies_.size());
    freeDirections_.resize(bodies_.size());
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::setPose(int robot, Vec2 position, double heading) {
    b2Body* b = bodies_[static_cast<std::size_t>(robot)];
    if (free_[static_cast<std::size_t>(robot)]) { // back into Box2D, where the new pose is checked
        free_[static_cast<std::size_t>(robot)] = 0;
        b->SetEnabled(true);
    }
    b->SetTransform(toBox2d(position), static_cast<float>(heading));
    b->SetLinearVelocity({0.0f, 0.0f});
    b->SetAngularVelocity(0.0f);
    commands_[static_cast<std::size_t>(robot)] = {};
    freeStates_[static_cast<std::size_t>(robot)] = {};
}

void PhysicsWorld::setVelocity(int robot, Vec2 velocity, double angularVelocity) {
    commands_[static_cast<std::size_t>(robot)] = {static_cast<float>(velocity.x * S),
                                                  static_cast<float>(velocity.y * S),
                                                  static_cast<float>(angularVelocity)};
}

void PhysicsWorld::plan(double dt) {
    const std::size_t n = bodies_.size();
    // Where each robot is and how fast it goes, now and as commanded (m, m/s). Within the step every
    // robot's velocity lies between the two unless a contact changes it: the drive pulls it from one
    // towards the other along a straight line (the command is fixed in the world frame for the step).
    for (std::size_t k = 0; k < n; ++k) {
        if (free_[k]) {
            at_[k] = freeStates_[k].position / S;
            now_[k] = freeStates_[k].velocity / S;
        } else {
            const b2Vec2 p = bodies_[k]->GetPosition();
            const b2Vec2 v = bodies_[k]->GetLinearVelocity();
            at_[k] = {p.x / S, p.y / S};
            now_[k] = {v.x / S, v.y / S};
        }
        commanded_[k] = Vec2{commands_[k].vx, commands_[k].vy} / S;
    }
    // 1. Free robots. No body moves faster than the fastest current or commanded speed (contacts without
    // restitution only share momentum), so in dt none travels farther than `reach`. A robot alone in
    // Box2D's terms closes on a wall or a body at most by its own speed towards it (its velocity stays
    // between the two above), and the other body closes on it by at most `reach`. (A free robot is out of
    // Box2D for the step, so nothing there holds it back: the bound is all that keeps bodies out of it.)
    // The margin covers what the position correction moves on top (overlaps of a few mm).
    double fastest2 = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        fastest2 = std::max({fastest2, now_[k].squaredLength(), commanded_[k].squaredLength()});
    }
    constexpr double kMargin = 0.01; // m
    const double reach = std::sqrt(fastest2) * dt;
    const auto towards = [&](std::size_t k, Vec2 u) {
        return std::max({now_[k].dot(u), commanded_[k].dot(u), 0.0});
    };
    // Only walls and pairs within reach matter below; they are few, so they are listed once.
    nearWalls_.clear();
    nearPairs_.clear();
    for (std::size_t k = 0; k < n; ++k) {
        for (const Wall& w : walls_) {
            const double gap = w.signedDistance(at_[k]) - robotRadius_;
            if (gap <= reach + kMargin) {
                nearWalls_.push_back({k, k, gap, -w.inwardNormal});
            }
        }
    }
    const double pairGap = 2.0 * robotRadius_ + 2.0 * reach + kMargin; // beyond it no pair can meet
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            const Vec2 d = at_[j] - at_[i];
            const double d2 = d.squaredLength();
            if (d2 < pairGap * pairGap) {
                const double dist = std::sqrt(d2);
                nearPairs_.push_back({i, j, dist - 2.0 * robotRadius_, d / dist});
            }
        }
    }
    std::fill(free_.begin(), free_.end(), static_cast<char>(settings_.freeMotion));
    // (A robot moved freely in the last step that now overlaps a wall or body was reached after all.)
    for (const Near& w : nearWalls_) {
        missedContacts_ += wasFree_[w.i] && w.gap < 0.0;
        if (w.gap <= towards(w.i, w.u) * dt + 0.5 * kMargin) {
            free_[w.i] = 0;
        }
    }
    for (const Near& p : nearPairs_) {
        missedContacts_ += (wasFree_[p.i] || wasFree_[p.j]) && p.gap < 0.0;
        if (p.gap <= towards(p.i, p.u) * dt + reach + kMargin) {
            free_[p.i] = 0;
        }
        if (p.gap <= towards(p.j, -p.u) * dt + reach + kMargin) {
            free_[p.j] = 0;
        }
    }
    // 2. Sub-steps for the rest. A new contact is found only once bodies overlap, so it sinks in by up to
    // the closing speed times one sub-step; the configured sub-steps keep that within one sub-step's travel
    // at full speed (2.4 mm). Fewer are taken when no pair that can meet in this step closes that fast
    // (pairs moving apart or out of reach do not meet). Touching pairs count like the others: a contact
    // that a drive presses on sinks in as far with long sub-steps (1.7 cm with one sub-step of 100 ms).
    if (!settings_.adaptiveSubsteps) {
        substeps_ = settings_.substeps;
        return;
    }
    double closing = 0.0;
    for (const Near& w : nearWalls_) {
        const double c = towards(w.i, w.u);
        if (!free_[w.i] && c > 0.0 && w.gap <= c * dt + kMargin) {
            closing = std::max(closing, c);
        }
    }
    for (const Near& p : nearPairs_) {
        const double c = towards(p.i, p.u) + towards(p.j, -p.u);
        if (!free_[p.i] && !free_[p.j] && c > 0.0 && p.gap <= c * dt + kMargin) {
            closing = std::max(closing, c);
        }
    }
    const double maxSink = epuck::kMaxWheelSpeed * dt / settings_.substeps;
    substeps_ = std::clamp(static_cast<int>(std::ceil(closing * dt / maxSink - 1e-9)), 1, settings_.substeps);
}

void PhysicsWorld::step(double dt) {
    const std::size_t n = bodies_.size();
    const float h = static_cast<float>(dt / settings_.substeps);
    // Robots no contact can reach this step leave Box2D (disabled: no solver, no broad phase) and move by
    // FreeMotion; robots that can be reached again return to it with their pose and velocities.
    wasFree_ = free_;
    plan(dt);
    for (std::size_t k = 0; k < n; ++k) {
        b2Body* b = bodies_[k];
        if (free_[k] && !wasFree_[k]) {
            const b2Vec2 p = b->GetPosition();
            const b2Vec2 v = b->GetLinearVelocity();
            freeStates_[k] = {{p.x, p.y}, b->GetAngle(), {v.x, v.y}, b->GetAngularVelocity()};
            b->SetEnabled(false);
        } else if (!free_[k] && wasFree_[k]) {
            const FreeMotion::State& s = freeStates_[k];
            b->SetTransform({static_cast<float>(s.position.x), static_cast<float>(s.position.y)},
                            static_cast<float>(s.angle));
            b->SetEnabled(true);
            b->SetLinearVelocity({static_cast<float>(s.velocity.x), static_cast<float>(s.velocity.y)});
            b->SetAngularVelocity(static_cast<float>(s.angularVelocity));
        }
    }
    const float hBox2d = static_cast<float>(dt / substeps_);
    const bool anyInBox2d = std::find(free_.begin(), free_.end(), 0) != free_.end();
    for (int i = 0; i < substeps_ && anyInBox2d; ++i) {
        // A motor joint aims at a pose: velocity error + (pose error) / h. Aiming each step at the pose one
        // step of the commanded velocity ahead makes that exactly "reach the commanded velocity", with no
        // pull back to any earlier path (as the reference's joints, which have no position correction).
        for (std::size_t k = 0; k < n; ++k) {
            if (free_[k]) {
                continue;
            }
            const b2Body* b = bodies_[k];
            const Command& c = commands_[k];
            drives_[k]->SetLinearOffset(b->GetPosition() + hBox2d * b2Vec2(c.vx, c.vy));
            drives_[k]->SetAngularOffset(b->GetAngle() + hBox2d * c.w);
        }
        world_->Step(hBox2d, settings_.velocityIterations, settings_.positionIterations);
    }
    const FreeMotion drive{epuck::kMaxDriveForce * S / epuck::kMass * h,
                           epuck::kMaxDriveTorque / epuck::kMomentOfInertia * h};
    for (std::size_t k = 0; k < n; ++k) {
        if (free_[k]) {
            FreeMotion::State& s = freeStates_[k];
            drive.advance(s, {commands_[k].vx, commands_[k].vy}, commands_[k].w, h, settings_.substeps);
            freeDirections_[k] = {std::cos(s.angle), std::sin(s.angle)};
            ++freeRobotSteps_;
        }
    }
}

Vec2 PhysicsWorld::position(int robot) const {
    const auto k = static_cast<std::size_t>(robot);
    if (free_[k]) {
        return freeStates_[k].position / S;
    }
    const b2Vec2 p = bodies_[k]->GetPosition();
    return {p.x / S, p.y / S};
}

Vec2 PhysicsWorld::headingDirection(int robot) const {
    const auto k = static_cast<std::size_t>(robot);
    if (free_[k]) {
        return freeDirections_[k];
    }
    const b2Rot& q = bodies_[k]->GetTransform().q;
    return {q.c, q.s};
}

double PhysicsWorld::box2dProfiledMilliseconds() const {
    return world_->GetProfile().step;
}

double PhysicsWorld::heading(int robot) const {
    const auto k = static_cast<std::size_t>(robot);
    return free_[k] ? freeStates_[k].angle : bodies_[k]->GetAngle();
}

} // namespace dtf::sim
