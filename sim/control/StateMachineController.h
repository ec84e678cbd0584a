// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/control/StateMachine.h"

#include <array>
#include <memory>

namespace dtf::sim {

/// Runs a StateMachine on one robot with the reference's step semantics (docs/model.md, "Finite-state
/// machines"): on the step a state is entered its behaviour is reset and run, and no condition is tested; on
/// later steps the behaviour runs, then the state's transitions are tried in a fresh random order and the
/// first whose condition holds fires. So every state lasts at least two steps, and a new behaviour first acts
/// on the step after its transition fired.
class StateMachineController final : public RobotController {
public:
    /// The machine must be valid (StateMachine::problem() empty); it is shared by every robot.
    explicit StateMachineController(std::shared_ptr<const StateMachine> machine);

    void reset() override;
    void step(const ReferenceModel3& rm3, base::RandomGenerator& rng, Actuation& out) override;
    int stateIndex() const override { return state_; }
    bool readsCameraNextStep() const override;

    /// A factory giving every robot its own controller of the same machine.
    static ControllerFactory factory(StateMachine machine);

private:
    std::shared_ptr<const StateMachine> machine_;
    std::array<BehaviourRunner, StateMachine::kMaxStates> runners_;
    std::array<bool, StateMachine::kMaxStates> conditionsReadCamera_{};
    int state_ = 0;
    bool entering_ = true;
};

} // namespace dtf::sim
