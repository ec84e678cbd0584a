// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/control/StateMachine.h"

#include <string>

namespace dtf::sim {

namespace {
bool isEmittable(Colour c) {
    return c == Colour::Off || c == Colour::Yellow || c == Colour::Magenta || c == Colour::Cyan;
}
bool isPerceivable(Colour c) {
    return c != Colour::Off;
}

std::string behaviourProblem(const Behaviour& b) {
    if (!isEmittable(b.emitted)) {
        return "emitted LED colour must be off, yellow, magenta or cyan";
    }
    switch (b.type) {
    case BehaviourType::Exploration:
        return b.randomWalkSteps >= 1 && b.randomWalkSteps <= 100 ? ""
                                                                  : "exploration's rwm must be in 1..100";
    case BehaviourType::Attraction:
        return b.attraction >= 1.0 && b.attraction <= 5.0 ? "" : "attraction's att must be in [1, 5]";
    case BehaviourType::Repulsion:
        return b.repulsion >= 1.0 && b.repulsion <= 5.0 ? "" : "repulsion's rep must be in [1, 5]";
    case BehaviourType::ColourFollowing:
    case BehaviourType::ColourElusion:
        if (!isPerceivable(b.colour)) {
            return "the colour followed or avoided (clr) must be 1..6";
        }
        return b.velocity > 0.0 ? "" : "vel must be positive";
    case BehaviourType::Stop:
    case BehaviourType::Phototaxis:
    case BehaviourType::AntiPhototaxis:
        return "";
    }
    return "unknown behaviour";
}

std::string conditionProblem(const Condition& c) {
    switch (c.type) {
    case ConditionType::NeighbourCount:
    case ConditionType::InvertedNeighbourCount:
        if (c.threshold < 1 || c.threshold > 10) {
            return "the neighbour threshold (p) must be an integer in 1..10";
        }
        return c.steepness >= 0.0 && c.steepness <= 20.0 ? "" : "the steepness (w) must be in [0, 20]";
    case ConditionType::ColourDetection:
        if (!isPerceivable(c.colour)) {
            return "the colour detected (l) must be 1..6";
        }
        [[fallthrough]];
    case ConditionType::BlackFloor:
    case ConditionType::GrayFloor:
    case ConditionType::WhiteFloor:
    case ConditionType::FixedProbability:
        return c.probability >= 0.0 && c.probability <= 1.0 ? "" : "the probability (p) must be in [0, 1]";
    }
    return "unknown condition";
}
} // namespace

std::string StateMachine::problem() const {
    const int n = static_cast<int>(states.size());
    if (n < 1 || n > kMaxStates) {
        return "a machine has 1 to 4 states, not " + std::to_string(n);
    }
    for (int k = 0; k < n; ++k) {
        const State& s = states[static_cast<std::size_t>(k)];
        const std::string where = "state " + std::to_string(k);
        if (std::string p = behaviourProblem(s.behaviour); !p.empty()) {
            return where + ": " + p;
        }
        const int m = static_cast<int>(s.transitions.size());
        if (n == 1 && m != 0) {
            return where + ": a machine of one state has no transitions";
        }
        if (n > 1 && (m < 1 || m > kMaxTransitions)) {
            return where + ": has " + std::to_string(m) + " transitions, must have 1 to 4";
        }
        for (int j = 0; j < m; ++j) {
            const Transition& t = s.transitions[static_cast<std::size_t>(j)];
            const std::string at = where + ", transition " + std::to_string(j) + ": ";
            if (t.destination == k) {
                return at + "destination " + std::to_string(t.destination) + " is the state itself";
            }
            if (t.destination < 0 || t.destination >= n) {
                return at + "destination " + std::to_string(t.destination) + " is not a state";
            }
            if (std::string p = conditionProblem(t.condition); !p.empty()) {
                return at + p;
            }
        }
    }
    return "";
}

bool StateMachine::readsCamera() const {
    for (const State& s : states) {
        if (s.behaviour.readsCamera()) {
            return true;
        }
        for (const Transition& t : s.transitions) {
            if (t.condition.readsCamera()) {
                return true;
            }
        }
    }
    return false;
}

} // namespace dtf::sim
