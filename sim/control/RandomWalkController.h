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
    /// readsCamera: declare that the camera is read every step (the default, so a benchmark of this
    /// controller simulates every sensor), or that it is never read (it is not: the walk uses proximity
    /// only).
    explicit RandomWalkController(int maxTurnSteps = 20, bool readsCamera = true)
        : maxTurnSteps_(maxTurnSteps), readsCamera_(readsCamera) {}

    void reset() override { turnStepsLeft_ = 0; }
    void step(const ReferenceModel3& rm3, base::RandomGenerator& rng, Actuation& out) override;
    int stateIndex() const override { return turnStepsLeft_ > 0 ? 1 : 0; }
    bool readsCameraNextStep() const override { return readsCamera_; }

    static ControllerFactory factory(int maxTurnSteps = 20, bool readsCamera = true);

private:
    int maxTurnSteps_;
    bool readsCamera_;
    int turnStepsLeft_ = 0;
    bool turnLeft_ = false;
};

} // namespace dtf::sim
