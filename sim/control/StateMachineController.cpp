// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/control/StateMachineController.h"

#include <stdexcept>

namespace dtf::sim {

StateMachineController::StateMachineController(std::shared_ptr<const StateMachine> machine)
    : machine_(std::move(machine)) {
    if (!machine_) {
        throw std::invalid_argument("state machine controller: no machine");
    }
    if (const std::string p = machine_->problem(); !p.empty()) {
        throw std::invalid_argument("state machine controller: " + p);
    }
    for (std::size_t k = 0; k < machine_->states.size(); ++k) {
        const State& s = machine_->states[k];
        runners_[k] = BehaviourRunner(s.behaviour);
        for (const Transition& t : s.transitions) {
            conditionsReadCamera_[k] = conditionsReadCamera_[k] || t.condition.readsCamera();
        }
    }
    reset();
}

void StateMachineController::reset() {
    state_ = 0;
    entering_ = true;
}

void StateMachineController::step(const ReferenceModel3& rm3, base::RandomGenerator& rng, Actuation& out) {
    BehaviourRunner& runner = runners_[static_cast<std::size_t>(state_)];
    if (entering_) {
        runner.reset();
    }
    runner.step(rm3, rng, out);
    if (entering_) {
        entering_ = false; // no condition is tested on the step a state is entered
        return;
    }
    const auto& transitions = machine_->states[static_cast<std::size_t>(state_)].transitions;
    std::array<int, StateMachine::kMaxTransitions> order{0, 1, 2, 3};
    const int m = static_cast<int>(transitions.size());
    rng.shuffle(order.data(), m);
    for (int i = 0; i < m; ++i) {
        const Transition& t = transitions[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
        if (t.condition.holds(rm3, rng)) {
            state_ = t.destination;
            entering_ = true;
            return;
        }
    }
}

bool StateMachineController::readsCameraNextStep() const {
    const auto k = static_cast<std::size_t>(state_);
    return runners_[k].behaviour().readsCamera() || (!entering_ && conditionsReadCamera_[k]);
}

ControllerFactory StateMachineController::factory(StateMachine machine) {
    auto shared = std::make_shared<const StateMachine>(std::move(machine));
    if (const std::string p = shared->problem(); !p.empty()) {
        throw std::invalid_argument("state machine: " + p);
    }
    return [shared](int) { return std::make_unique<StateMachineController>(shared); };
}

} // namespace dtf::sim
