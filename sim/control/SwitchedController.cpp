// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/control/SwitchedController.h"

#include <stdexcept>

namespace dtf::sim {

SwitchedController::SwitchedController(std::shared_ptr<const StateMachine> first,
                                       std::shared_ptr<const StateMachine> second)
    : first_(std::move(first)), second_(std::move(second)) {
}

void SwitchedController::reset() {
    first_.reset();
    second_.reset();
    switched_ = false;
}

void SwitchedController::step(const ReferenceModel3& rm3, base::RandomGenerator& rng, Actuation& out) {
    if (!switched_ && rm3.colourBlobCount(Colour::Blue) > 0) {
        switched_ = true;
        second_.reset();
    }
    (switched_ ? second_ : first_).step(rm3, rng, out);
}

int SwitchedController::stateIndex() const {
    return switched_ ? kSecondStateOffset + second_.stateIndex() : first_.stateIndex();
}

bool SwitchedController::readsCameraNextStep() const {
    return !switched_ || second_.readsCameraNextStep();
}

ControllerFactory SwitchedController::factory(StateMachine first, StateMachine second) {
    auto a = std::make_shared<const StateMachine>(std::move(first));
    auto b = std::make_shared<const StateMachine>(std::move(second));
    for (const auto* m : {a.get(), b.get()}) {
        if (const std::string p = m->problem(); !p.empty()) {
            throw std::invalid_argument(std::string(m == a.get() ? "first" : "second") +
                                        " state machine: " + p);
        }
    }
    return [a, b](int) { return std::make_unique<SwitchedController>(a, b); };
}

} // namespace dtf::sim
