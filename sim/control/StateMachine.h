// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/control/Behaviour.h"
#include "sim/control/Condition.h"

#include <string>
#include <vector>

namespace dtf::sim {

/// One outgoing transition: to state `destination` (an index into StateMachine::states, never the state
/// it leaves) when its condition holds.
struct Transition {
    int destination = 0;
    Condition condition;
    bool operator==(const Transition&) const = default;
};

struct State {
    Behaviour behaviour;
    std::vector<Transition> transitions;
    bool operator==(const State&) const = default;
};

/// A probabilistic finite-state machine of AutoMoDe (docs/model.md, "Finite-state machines"): 1 to 4 states,
/// state 0 initial, each state of a machine with more than one state having 1 to 4 outgoing transitions.
struct StateMachine {
    static constexpr int kMaxStates = 4;
    static constexpr int kMaxTransitions = 4;

    std::vector<State> states;
    bool operator==(const StateMachine&) const = default;

    /// Empty when the machine is valid; otherwise what is wrong, naming the state or transition
    /// ("state 1, transition 0: destination 1 is the state itself").
    std::string problem() const;
    /// Whether any behaviour or condition of the machine reads the camera.
    bool readsCamera() const;
};

/// AutoMoDe's destination index (`--nKxJ`): the index among the states other than the origin, in
/// increasing order; and back.
inline int destinationIndex(int origin, int destination) {
    return destination < origin ? destination : destination - 1;
}
inline int destinationFromIndex(int origin, int index) {
    return index < origin ? index : index + 1;
}

} // namespace dtf::sim
