// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/control/ParameterSpace.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dtf::core {

using sim::Behaviour;
using sim::BehaviourType;
using sim::Colour;
using sim::Condition;
using sim::ConditionType;
using sim::StateMachine;

namespace {

/// The irace parameter file of a module set, written line by line as AutoMoDe's grammar generator lays
/// it out: per state its behaviour and the behaviour's parameters, then its transitions with their
/// conditions' parameters. Several parameters share a switch (--pKxJ is a probability or a neighbour
/// threshold, whichever condition is chosen); their conditions never hold together.
std::string grammar(const std::string& name, bool colours) {
    std::ostringstream out;
    out << "# " << name << " finite-state machines, written by DTF Studio\n";
    out << "# name switch type domain | condition\n";
    const auto line = [&](const std::string& p, const std::string& flag, const std::string& domain,
                          const std::string& condition) {
        out << p << " \"" << flag << " \" " << domain << (condition.empty() ? "" : " | " + condition) << "\n";
    };
    const int states = StateMachine::kMaxStates;
    line("NumStates", "--nstates", "i (1, " + std::to_string(states) + ")", "");
    for (int k = 0; k < states; ++k) {
        const std::string K = std::to_string(k), S = "S" + K;
        line(S, "--s" + K, colours ? "c (0, 1, 4, 5, 8, 9)" : "c (0, 1, 2, 3, 4, 5)", "NumStates > " + K);
        line("RWM" + K, "--rwm" + K, "i (1, 100)", S + " == 0");
        line("ATT" + K, "--att" + K, "r (1, 5)", S + " == 4");
        line("REP" + K, "--rep" + K, "r (1, 5)", S + " == 5");
        if (colours) {
            line("VEL" + K, "--vel" + K, "c (1.0)", S + " %in% c(8, 9)");
            line("CLE" + K, "--cle" + K, "c (0, 4, 5, 6)", S + " %in% c(0, 1, 4, 5, 8, 9)");
            line("CLR" + K, "--clr" + K, "c (1, 2, 3, 4, 5, 6)", S + " %in% c(8, 9)");
        }
        const std::string NC = "NumConnections" + K;
        line(NC, "--n" + K, "i (1, " + std::to_string(StateMachine::kMaxTransitions) + ")",
             "NumStates > " + std::to_string(std::max(1, k)));
        for (int j = 0; j < StateMachine::kMaxTransitions; ++j) {
            const std::string KJ = K + "x" + std::to_string(j), C = "C" + KJ;
            const std::string has = NC + " > " + std::to_string(j);
            // The destination's index skips the state itself: 0 .. NumStates - 2.
            line("N" + KJ, "--n" + KJ, "i (0, \"NumStates-" + std::to_string(2) + "\")", has);
            line(C, "--c" + KJ, colours ? "c (0, 1, 2, 3, 4, 5, 7)" : "c (0, 1, 2, 3, 4, 5)", has);
            line("P" + KJ, "--p" + KJ, "r (0, 1)",
                 C + (colours ? " %in% c(0, 1, 2, 5, 7)" : " %in% c(0, 1, 2, 5)"));
            line("B" + KJ, "--p" + KJ, "i (1, 10)", C + " == 3");
            line("W" + KJ, "--w" + KJ, "r (0, 20)", C + " == 3");
            line("BI" + KJ, "--p" + KJ, "i (1, 10)", C + " == 4");
            line("WI" + KJ, "--w" + KJ, "r (0, 20)", C + " == 4");
            if (colours) {
                line("L" + KJ, "--l" + KJ, "c (1, 2, 3, 4, 5, 6)", C + " == 7");
            }
        }
    }
    return out.str();
}

/// A parameter's value as a number: categorical values are texts of numbers ("4", "1.0").
double numberOf(const Value& v) {
    return v.kind == Value::Kind::Text ? std::stod(v.text) : v.number;
}

} // namespace

const ParameterSpace& ParameterSpace::tuttiFrutti() {
    static const ParameterSpace s("tuttifrutti", grammar("tuttifrutti", true));
    return s;
}

const ParameterSpace& ParameterSpace::chocolate() {
    static const ParameterSpace s("chocolate", grammar("chocolate", false));
    return s;
}

ParameterSpace::ParameterSpace(std::string name, std::string text)
    : name_(std::move(name)), text_(std::move(text)), space_(TuningSpace::parse(text_, name_)) {
    numStates_ = space_.indexOf("NumStates");
    for (int k = 0; k < StateMachine::kMaxStates; ++k) {
        const std::string K = std::to_string(k);
        StateSlots& s = slots_[static_cast<std::size_t>(k)];
        s = {space_.indexOf("S" + K),
             space_.indexOf("RWM" + K),
             space_.indexOf("ATT" + K),
             space_.indexOf("REP" + K),
             space_.indexOf("VEL" + K),
             space_.indexOf("CLE" + K),
             space_.indexOf("CLR" + K),
             space_.indexOf("NumConnections" + K),
             {}};
        for (int j = 0; j < StateMachine::kMaxTransitions; ++j) {
            const std::string KJ = K + "x" + std::to_string(j);
            s.transition[static_cast<std::size_t>(j)] = {space_.indexOf("N" + KJ),  space_.indexOf("C" + KJ),
                                                         space_.indexOf("P" + KJ),  space_.indexOf("B" + KJ),
                                                         space_.indexOf("W" + KJ),  space_.indexOf("BI" + KJ),
                                                         space_.indexOf("WI" + KJ), space_.indexOf("L" + KJ)};
        }
    }
}

StateMachine ParameterSpace::toMachine(const Configuration& c) const {
    if (const std::string p = space_.problem(c); !p.empty()) {
        throw std::invalid_argument(name_ + " configuration: " + p);
    }
    const auto has = [&](int slot) { return slot >= 0 && !c[static_cast<std::size_t>(slot)].isNa(); };
    const auto value = [&](int slot) { return numberOf(c[static_cast<std::size_t>(slot)]); };
    const auto integer = [&](int slot) { return static_cast<int>(value(slot)); };
    StateMachine m;
    const int states = integer(numStates_);
    for (int k = 0; k < states; ++k) {
        const StateSlots& slot = slots_[static_cast<std::size_t>(k)];
        sim::State s;
        Behaviour& b = s.behaviour;
        b.type = static_cast<BehaviourType>(integer(slot.behaviour));
        if (has(slot.randomWalk)) {
            b.randomWalkSteps = integer(slot.randomWalk);
        }
        if (has(slot.attraction)) {
            b.attraction = value(slot.attraction);
        }
        if (has(slot.repulsion)) {
            b.repulsion = value(slot.repulsion);
        }
        if (has(slot.velocity)) {
            b.velocity = value(slot.velocity);
        }
        if (has(slot.emitted)) {
            b.emitted = static_cast<Colour>(integer(slot.emitted));
        }
        if (has(slot.followed)) {
            b.colour = static_cast<Colour>(integer(slot.followed));
        }
        const int transitions = has(slot.transitions) ? integer(slot.transitions) : 0;
        for (int j = 0; j < transitions; ++j) {
            const TransitionSlots& t = slot.transition[static_cast<std::size_t>(j)];
            sim::Transition out;
            out.destination = sim::destinationFromIndex(k, integer(t.destination));
            Condition& cond = out.condition;
            cond.type = static_cast<ConditionType>(integer(t.condition));
            if (has(t.probability)) {
                cond.probability = value(t.probability);
            }
            if (has(t.threshold)) {
                cond.threshold = integer(t.threshold);
                cond.steepness = value(t.steepness);
            }
            if (has(t.invertedThreshold)) {
                cond.threshold = integer(t.invertedThreshold);
                cond.steepness = value(t.invertedSteepness);
            }
            if (has(t.colour)) {
                cond.colour = static_cast<Colour>(integer(t.colour));
            }
            s.transitions.push_back(out);
        }
        m.states.push_back(std::move(s));
    }
    return m;
}

Configuration ParameterSpace::fromMachine(const StateMachine& m) const {
    if (const std::string p = m.problem(); !p.empty()) {
        throw std::invalid_argument("invalid machine: " + p);
    }
    Configuration c(space_.parameters().size(), Value::na());
    const auto set = [&](int slot, const char* what, double v) {
        if (slot < 0) {
            throw std::invalid_argument(std::string("the machine needs ") + what + ", which " + name_ +
                                        " does not have");
        }
        const TuningParameter& p = space_.parameters()[static_cast<std::size_t>(slot)];
        if (p.isNumeric()) {
            c[static_cast<std::size_t>(slot)] = Value::of(v);
            return;
        }
        // A categorical value: the text of the parameter's own value that is this number ("1.0" for 1).
        for (const std::string& text : p.values) {
            if (std::stod(text) == v) {
                c[static_cast<std::size_t>(slot)] = Value::of(text);
                return;
            }
        }
        throw std::invalid_argument(std::string("the machine's ") + what + " " + Value::of(v).str() +
                                    " is not one of " + name_ + "'s values of " + p.name);
    };
    set(numStates_, "a number of states", static_cast<double>(m.states.size()));
    for (std::size_t k = 0; k < m.states.size(); ++k) {
        const StateSlots& slot = slots_[k];
        const sim::State& s = m.states[k];
        const Behaviour& b = s.behaviour;
        set(slot.behaviour, "behaviour", static_cast<int>(b.type));
        switch (b.type) {
        case BehaviourType::Exploration:
            set(slot.randomWalk, "random-walk steps", b.randomWalkSteps);
            break;
        case BehaviourType::Attraction:
            set(slot.attraction, "attraction", b.attraction);
            break;
        case BehaviourType::Repulsion:
            set(slot.repulsion, "repulsion", b.repulsion);
            break;
        case BehaviourType::ColourFollowing:
        case BehaviourType::ColourElusion:
            set(slot.velocity, "colour velocity", b.velocity);
            set(slot.followed, "followed colour", static_cast<int>(b.colour));
            break;
        default:
            break;
        }
        if (slot.emitted >= 0 && space_.isActive(slot.emitted, c)) {
            set(slot.emitted, "LED colour", static_cast<int>(b.emitted));
        } else if (b.emitted != Colour::Off) {
            throw std::invalid_argument("state " + std::to_string(k) + " emits a colour, which " + name_ +
                                        " cannot");
        }
        if (m.states.size() > 1) {
            set(slot.transitions, "transitions", static_cast<double>(s.transitions.size()));
        }
        for (std::size_t j = 0; j < s.transitions.size(); ++j) {
            const TransitionSlots& t = slot.transition[j];
            const sim::Transition& tr = s.transitions[j];
            set(t.destination, "destination", sim::destinationIndex(static_cast<int>(k), tr.destination));
            const Condition& cond = tr.condition;
            set(t.condition, "condition", static_cast<int>(cond.type));
            switch (cond.type) {
            case ConditionType::NeighbourCount:
                set(t.threshold, "neighbour threshold", cond.threshold);
                set(t.steepness, "steepness", cond.steepness);
                break;
            case ConditionType::InvertedNeighbourCount:
                set(t.invertedThreshold, "neighbour threshold", cond.threshold);
                set(t.invertedSteepness, "steepness", cond.steepness);
                break;
            case ConditionType::ColourDetection:
                set(t.colour, "detected colour", static_cast<int>(cond.colour));
                [[fallthrough]];
            default:
                set(t.probability, "probability", cond.probability);
                break;
            }
        }
    }
    if (const std::string p = space_.problem(c); !p.empty()) {
        throw std::invalid_argument("the machine is not in " + name_ + ": " + p);
    }
    return c;
}

} // namespace dtf::core
