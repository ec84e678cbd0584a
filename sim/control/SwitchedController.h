// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/control/StateMachineController.h"

namespace dtf::sim {

/// Two state machines joined by a fixed switch (DTF-2SO and the manual baseline, docs/model.md, "Finite-state
/// machines"): a robot runs the first until its camera first sees a blue block, then the second for good.
///
/// The switch is tested at the start of each step on what the camera saw in that step's sensing, and the
/// second machine then starts in its state 0 on that same step. Recorded states are the first machine's
/// 0-3 and the second's 4-7.
class SwitchedController final : public RobotController {
public:
    static constexpr int kSecondStateOffset = StateMachine::kMaxStates;

    SwitchedController(std::shared_ptr<const StateMachine> first, std::shared_ptr<const StateMachine> second);

    void reset() override;
    void step(const ReferenceModel3& rm3, base::RandomGenerator& rng, Actuation& out) override;
    int stateIndex() const override;
    /// Always while in the first machine: it watches for blue.
    bool readsCameraNextStep() const override;
    bool switched() const { return switched_; }

    static ControllerFactory factory(StateMachine first, StateMachine second);

private:
    StateMachineController first_;
    StateMachineController second_;
    bool switched_ = false;
};

} // namespace dtf::sim
