// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/control/Behaviour.h"

#include "sim/robot/Epuck.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dtf::sim {

std::optional<BehaviourType> behaviourTypeFromId(int id) {
    switch (id) {
    case 0:
    case 1:
    case 2:
    case 3:
    case 4:
    case 5:
    case 8:
    case 9:
        return static_cast<BehaviourType>(id);
    default:
        return std::nullopt;
    }
}

std::string_view behaviourName(BehaviourType type) {
    switch (type) {
    case BehaviourType::Exploration:
        return "exploration";
    case BehaviourType::Stop:
        return "stop";
    case BehaviourType::Phototaxis:
        return "phototaxis";
    case BehaviourType::AntiPhototaxis:
        return "anti-phototaxis";
    case BehaviourType::Attraction:
        return "attraction";
    case BehaviourType::Repulsion:
        return "repulsion";
    case BehaviourType::ColourFollowing:
        return "color-following";
    case BehaviourType::ColourElusion:
        return "color-elusion";
    }
    return "unknown";
}

void wheelsTowards(Vec2 direction, Actuation& out) {
    if (direction.x == 0.0 && direction.y == 0.0) {
        out.leftWheel = out.rightWheel = 0.0;
        return;
    }
    double angle = std::atan2(direction.y, direction.x);
    if (angle < 0.0) {
        angle += 2.0 * std::numbers::pi; // [0, 2 pi), as the reference
    }
    double left = 1.0, right = 1.0;
    if (angle > 0.0 && angle < std::numbers::pi) { // target on the left
        left = std::cos(angle);
    } else {
        right = std::cos(angle);
    }
    const double scale = epuck::kMaxWheelSpeed / std::max(std::abs(left), std::abs(right));
    out.leftWheel = left * scale;
    out.rightWheel = right * scale;
}

namespace {
/// "If the result is shorter than 0.1, go straight" (every vector behaviour but the colour ones).
Vec2 straightWhenWeak(Vec2 v) {
    return v.squaredLength() < 0.01 ? Vec2{1.0, 0.0} : v;
}

Vec2 unitAtAngleOf(Vec2 v) {
    // With nothing seen the reference's angle is atan2(0, 0) = 0, straight ahead. Tested, not left to
    // atan2: a zero vector turned into the robot's frame may carry a negative zero, and atan2(0, -0) is pi.
    if (v.x == 0.0 && v.y == 0.0) {
        return {1.0, 0.0};
    }
    const double a = std::atan2(v.y, v.x);
    return {std::cos(a), std::sin(a)};
}
} // namespace

void BehaviourRunner::reset() {
    turning_ = false;
    turnLeft_ = false;
    turnStepsLeft_ = 0;
}

void BehaviourRunner::step(const ReferenceModel3& rm3, base::RandomGenerator& rng, Actuation& out) {
    const Behaviour& b = behaviour_;
    const Vec2 prox = rm3.proximityVector();
    out.led = b.emitted;
    switch (b.type) {
    case BehaviourType::Exploration: {
        constexpr double v = epuck::kMaxWheelSpeed;
        if (!turning_) {
            out.leftWheel = out.rightWheel = v;
            // An obstacle in the front half (value >= 0.1, angle within +-90 degrees): turn away from it
            // for a random number of steps in [0, rwm].
            if (prox.squaredLength() >= 0.01 && prox.x >= 0.0) {
                turning_ = true;
                turnStepsLeft_ = static_cast<int>(rng.uniformInt(0, b.randomWalkSteps));
                turnLeft_ = prox.y < 0.0; // obstacle on the right
            }
        } else {
            out.leftWheel = turnLeft_ ? -v : v;
            out.rightWheel = turnLeft_ ? v : -v;
            --turnStepsLeft_;
            if (turnStepsLeft_ <= 0) {
                turning_ = false;
                turnStepsLeft_ = 0;
            }
        }
        return;
    }
    case BehaviourType::Stop:
        out.leftWheel = out.rightWheel = 0.0;
        return;
    case BehaviourType::Phototaxis:
    case BehaviourType::AntiPhototaxis: {
        // No light in these arenas: the light term is zero and only obstacle avoidance acts.
        const ReferenceModel3::Light light = rm3.light();
        Vec2 l = light.value > 0.0 ? Vec2{std::cos(light.angle), std::sin(light.angle)} : Vec2{};
        if (b.type == BehaviourType::AntiPhototaxis) {
            l = -l;
        }
        wheelsTowards(straightWhenWeak(l - prox * 5.0), out);
        out.led = Colour::Off; // Chocolate's phototaxis does not touch the LEDs
        return;
    }
    case BehaviourType::Attraction: {
        const Vec2 a = rm3.neighbourAttraction() * b.attraction;
        wheelsTowards(straightWhenWeak(a - prox * 6.0), out);
        return;
    }
    case BehaviourType::Repulsion: {
        // The reference multiplies by alpha twice (inside the sum and outside): kept, it is what the
        // designed controllers were tuned against.
        const Vec2 a = rm3.neighbourAttraction() * b.repulsion;
        wheelsTowards(straightWhenWeak(a * -b.repulsion - prox * 5.0), out);
        return;
    }
    case BehaviourType::ColourFollowing: {
        const Vec2 c = rm3.colourVector(b.colour);
        wheelsTowards(unitAtAngleOf(c) * b.velocity - prox * 6.0, out);
        return;
    }
    case BehaviourType::ColourElusion: {
        const Vec2 c = rm3.colourVector(b.colour);
        const Vec2 away = (c.x != 0.0 || c.y != 0.0) ? unitAtAngleOf(c) * -b.velocity : Vec2{b.velocity, 0.0};
        wheelsTowards(away - prox * 5.0, out);
        return;
    }
    }
}

} // namespace dtf::sim
