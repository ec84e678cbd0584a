// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/control/RobotController.h"

namespace dtf::sim {

/// The built-in test controller: drive straight at full speed; when the proximity vector points into the
/// front half and is at least 0.1 long, spin away from it for a random 0..maxTurnSteps steps.
/// LEDs show yellow while driving and cyan while turning, so cameras have something to see.
class RandomWalkController final : public RobotController {
public:
    explicit RandomWalkController(int maxTurnSteps = 20) : maxTurnSteps_(maxTurnSteps) {}

    void reset() override { turnStepsLeft_ = 0; }
    void step(const ReferenceModel3& rm3, RandomGenerator& rng, Actuation& out) override;
    int stateIndex() const override { return turnStepsLeft_ > 0 ? 1 : 0; }

    static ControllerFactory factory(int maxTurnSteps = 20);

private:
    int maxTurnSteps_;
    int turnStepsLeft_ = 0;
    bool turnLeft_ = false;
};

} // namespace dtf::sim
