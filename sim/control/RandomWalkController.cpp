// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/control/RandomWalkController.h"

#include "sim/robot/Epuck.h"

namespace dtf::sim {

void RandomWalkController::step(const ReferenceModel3& rm3, base::RandomGenerator& rng, Actuation& out) {
    constexpr double v = epuck::kMaxWheelSpeed;
    if (turnStepsLeft_ <= 0) {
        const Vec2 prox = rm3.proximityVector();
        if (prox.squaredLength() >= 0.01 && prox.x >= 0.0) {
            turnStepsLeft_ = static_cast<int>(rng.uniformInt(0, maxTurnSteps_));
            turnLeft_ = prox.y < 0.0; // obstacle on the right: turn left
        }
    }
    if (turnStepsLeft_ > 0) {
        --turnStepsLeft_;
        out.leftWheel = turnLeft_ ? -v : v;
        out.rightWheel = turnLeft_ ? v : -v;
        out.led = Colour::Cyan;
    } else {
        out.leftWheel = v;
        out.rightWheel = v;
        out.led = Colour::Yellow;
    }
}

ControllerFactory RandomWalkController::factory(int maxTurnSteps, bool readsCamera) {
    return [maxTurnSteps, readsCamera](int) {
        return std::make_unique<RandomWalkController>(maxTurnSteps, readsCamera);
    };
}

} // namespace dtf::sim
