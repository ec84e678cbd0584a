// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/control/ParameterSpace.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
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
constexpr double kInactive = std::numeric_limits<double>::quiet_NaN();

ActivationTest greaterThan(std::string p, double v) {
    return {std::move(p), ActivationTest::Kind::GreaterThan, {v}};
}
ActivationTest oneOf(std::string p, std::vector<double> v) {
    return {std::move(p), ActivationTest::Kind::OneOf, std::move(v)};
}

Parameter integer(std::string name, std::string flag, double lo, double hi,
                  std::vector<ActivationTest> when) {
    Parameter p;
    p.name = std::move(name);
    p.flag = std::move(flag);
    p.type = ParameterType::Integer;
    p.lower = lo;
    p.upper = hi;
    p.activeWhen = std::move(when);
    return p;
}

Parameter real(std::string name, std::string flag, double lo, double hi, std::vector<ActivationTest> when) {
    Parameter p = integer(std::move(name), std::move(flag), lo, hi, std::move(when));
    p.type = ParameterType::Real;
    return p;
}

Parameter categorical(std::string name, std::string flag, std::vector<double> values,
                      std::vector<ActivationTest> when) {
    Parameter p;
    p.name = std::move(name);
    p.flag = std::move(flag);
    p.type = ParameterType::Categorical;
    p.values = std::move(values);
    p.activeWhen = std::move(when);
    return p;
}

std::string text(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}
} // namespace

namespace {
ParameterSpace::Configuration emptyConfiguration(std::size_t n) {
    return ParameterSpace::Configuration(n, kInactive);
}
} // namespace

ParameterSpace ParameterSpace::tuttiFrutti() {
    ParameterSpace space;
    space.name_ = "tuttifrutti";
    auto& ps = space.parameters_;
    ps.push_back(integer("NumStates", "--nstates", 1, StateMachine::kMaxStates, {}));
    for (int k = 0; k < StateMachine::kMaxStates; ++k) {
        const std::string K = std::to_string(k);
        const std::string S = "S" + K;
        ps.push_back(categorical(S, "--s" + K, {0, 1, 4, 5, 8, 9}, {greaterThan("NumStates", k)}));
        ps.push_back(integer("RWM" + K, "--rwm" + K, 1, 100, {oneOf(S, {0})}));
        ps.push_back(real("ATT" + K, "--att" + K, 1, 5, {oneOf(S, {4})}));
        ps.push_back(real("REP" + K, "--rep" + K, 1, 5, {oneOf(S, {5})}));
        ps.push_back(categorical("VEL" + K, "--vel" + K, {1.0}, {oneOf(S, {8, 9})}));
        ps.push_back(categorical("CLE" + K, "--cle" + K, {0, 4, 5, 6}, {oneOf(S, {0, 1, 4, 5, 8, 9})}));
        ps.push_back(categorical("CLR" + K, "--clr" + K, {1, 2, 3, 4, 5, 6}, {oneOf(S, {8, 9})}));
        const std::string NC = "NumConnections" + K;
        ps.push_back(integer(NC, "--n" + K, 1, StateMachine::kMaxTransitions,
                             {greaterThan("NumStates", std::max(1, k))}));
        for (int j = 0; j < StateMachine::kMaxTransitions; ++j) {
            const std::string KJ = K + "x" + std::to_string(j);
            const std::string C = "C" + KJ;
            Parameter n =
                integer("N" + KJ, "--n" + KJ, 0, StateMachine::kMaxStates - 2, {greaterThan(NC, j)});
            n.upperFrom = "NumStates";
            n.upperOffset = -2;
            ps.push_back(n);
            ps.push_back(categorical(C, "--c" + KJ, {0, 1, 2, 3, 4, 5, 7}, {greaterThan(NC, j)}));
            ps.push_back(real("P" + KJ, "--p" + KJ, 0, 1, {oneOf(C, {0, 1, 2, 5, 7})}));
            ps.push_back(integer("B" + KJ, "--p" + KJ, 1, 10, {oneOf(C, {3})}));
            ps.push_back(real("W" + KJ, "--w" + KJ, 0, 20, {oneOf(C, {3})}));
            ps.push_back(integer("BI" + KJ, "--p" + KJ, 1, 10, {oneOf(C, {4})}));
            ps.push_back(real("WI" + KJ, "--w" + KJ, 0, 20, {oneOf(C, {4})}));
            ps.push_back(categorical("L" + KJ, "--l" + KJ, {1, 2, 3, 4, 5, 6}, {oneOf(C, {7})}));
        }
    }
    return space;
}

ParameterSpace ParameterSpace::chocolate() {
    ParameterSpace space = tuttiFrutti();
    space.name_ = "chocolate";
    std::vector<Parameter> kept;
    for (Parameter p : space.parameters_) {
        const auto is = [&p](const char* prefix) {
            return p.name.starts_with(prefix) && p.name.size() > std::string_view(prefix).size() &&
                   std::isdigit(static_cast<unsigned char>(p.name[std::string_view(prefix).size()]));
        };
        if (is("VEL") || is("CLE") || is("CLR") || is("L")) {
            continue;
        }
        if (is("S")) {
            p.values = {0, 1, 2, 3, 4, 5};
        } else if (is("C")) {
            p.values = {0, 1, 2, 3, 4, 5};
        } else if (is("P")) {
            p.activeWhen[0].values = {0, 1, 2, 5};
        }
        kept.push_back(std::move(p));
    }
    space.parameters_ = std::move(kept);
    return space;
}

int ParameterSpace::indexOf(const std::string& name) const {
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        if (parameters_[i].name == name) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

bool ParameterSpace::isActive(std::size_t i, const Configuration& c) const {
    for (const ActivationTest& t : parameters_[i].activeWhen) {
        const int j = indexOf(t.parameter);
        if (j < 0 || std::isnan(c[static_cast<std::size_t>(j)])) {
            return false;
        }
        const double v = c[static_cast<std::size_t>(j)];
        const bool ok = t.kind == ActivationTest::Kind::GreaterThan
                            ? v > t.values[0]
                            : std::find(t.values.begin(), t.values.end(), v) != t.values.end();
        if (!ok) {
            return false;
        }
    }
    return true;
}

double ParameterSpace::upperBound(std::size_t i, const Configuration& c) const {
    const Parameter& p = parameters_[i];
    if (p.upperFrom.empty()) {
        return p.upper;
    }
    const int j = indexOf(p.upperFrom);
    return j < 0 ? p.upper : c[static_cast<std::size_t>(j)] + p.upperOffset;
}

ParameterSpace::Configuration ParameterSpace::sample(sim::RandomGenerator& rng) const {
    Configuration c = emptyConfiguration(parameters_.size());
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        if (!isActive(i, c)) {
            continue;
        }
        const Parameter& p = parameters_[i];
        switch (p.type) {
        case ParameterType::Integer:
            c[i] = static_cast<double>(rng.uniformInt(static_cast<std::int64_t>(p.lower),
                                                      static_cast<std::int64_t>(upperBound(i, c))));
            break;
        case ParameterType::Real:
            c[i] = rng.uniform(p.lower, p.upper);
            break;
        case ParameterType::Categorical:
            c[i] = p.values[static_cast<std::size_t>(
                rng.uniformInt(0, static_cast<std::int64_t>(p.values.size()) - 1))];
            break;
        }
    }
    return c;
}

std::string ParameterSpace::problem(const Configuration& c) const {
    if (c.size() != parameters_.size()) {
        return "a configuration of " + name_ + " has " + std::to_string(parameters_.size()) +
               " values, not " + std::to_string(c.size());
    }
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        const Parameter& p = parameters_[i];
        const bool active = isActive(i, c);
        if (active == std::isnan(c[i])) {
            return p.name + (active ? " is active but has no value" : " is inactive but has a value");
        }
        if (!active) {
            continue;
        }
        const double v = c[i];
        switch (p.type) {
        case ParameterType::Integer:
            if (v != std::floor(v)) {
                return p.name + " = " + text(v) + " is not an integer";
            }
            [[fallthrough]];
        case ParameterType::Real:
            if (v < p.lower || v > upperBound(i, c)) {
                return p.name + " = " + text(v) + " is outside [" + text(p.lower) + ", " +
                       text(upperBound(i, c)) + "]";
            }
            break;
        case ParameterType::Categorical:
            if (std::find(p.values.begin(), p.values.end(), v) == p.values.end()) {
                return p.name + " = " + text(v) + " is not one of its values";
            }
            break;
        }
    }
    return "";
}

StateMachine ParameterSpace::toMachine(const Configuration& c) const {
    if (const std::string p = problem(c); !p.empty()) {
        throw std::invalid_argument(name_ + " configuration: " + p);
    }
    const auto value = [&](const std::string& n) {
        const int i = indexOf(n);
        return i < 0 ? kInactive : c[static_cast<std::size_t>(i)];
    };
    const auto has = [&](const std::string& n) { return !std::isnan(value(n)); };
    StateMachine m;
    const int states = static_cast<int>(value("NumStates"));
    for (int k = 0; k < states; ++k) {
        const std::string K = std::to_string(k);
        sim::State s;
        Behaviour& b = s.behaviour;
        b.type = static_cast<BehaviourType>(static_cast<int>(value("S" + K)));
        if (has("RWM" + K)) {
            b.randomWalkSteps = static_cast<int>(value("RWM" + K));
        }
        if (has("ATT" + K)) {
            b.attraction = value("ATT" + K);
        }
        if (has("REP" + K)) {
            b.repulsion = value("REP" + K);
        }
        if (has("VEL" + K)) {
            b.velocity = value("VEL" + K);
        }
        if (has("CLE" + K)) {
            b.emitted = static_cast<Colour>(static_cast<int>(value("CLE" + K)));
        }
        if (has("CLR" + K)) {
            b.colour = static_cast<Colour>(static_cast<int>(value("CLR" + K)));
        }
        const int transitions = has("NumConnections" + K) ? static_cast<int>(value("NumConnections" + K)) : 0;
        for (int j = 0; j < transitions; ++j) {
            const std::string KJ = K + "x" + std::to_string(j);
            sim::Transition t;
            t.destination = sim::destinationFromIndex(k, static_cast<int>(value("N" + KJ)));
            Condition& cond = t.condition;
            cond.type = static_cast<ConditionType>(static_cast<int>(value("C" + KJ)));
            if (has("P" + KJ)) {
                cond.probability = value("P" + KJ);
            }
            if (has("B" + KJ)) {
                cond.threshold = static_cast<int>(value("B" + KJ));
                cond.steepness = value("W" + KJ);
            }
            if (has("BI" + KJ)) {
                cond.threshold = static_cast<int>(value("BI" + KJ));
                cond.steepness = value("WI" + KJ);
            }
            if (has("L" + KJ)) {
                cond.colour = static_cast<Colour>(static_cast<int>(value("L" + KJ)));
            }
            s.transitions.push_back(t);
        }
        m.states.push_back(std::move(s));
    }
    return m;
}

ParameterSpace::Configuration ParameterSpace::fromMachine(const StateMachine& m) const {
    if (const std::string p = m.problem(); !p.empty()) {
        throw std::invalid_argument("invalid machine: " + p);
    }
    Configuration c = emptyConfiguration(parameters_.size());
    const auto set = [&](const std::string& n, double v) {
        const int i = indexOf(n);
        if (i < 0) {
            throw std::invalid_argument("the machine needs " + n + ", which " + name_ + " does not have");
        }
        c[static_cast<std::size_t>(i)] = v;
    };
    set("NumStates", static_cast<double>(m.states.size()));
    for (std::size_t k = 0; k < m.states.size(); ++k) {
        const std::string K = std::to_string(k);
        const sim::State& s = m.states[k];
        const Behaviour& b = s.behaviour;
        set("S" + K, static_cast<int>(b.type));
        switch (b.type) {
        case BehaviourType::Exploration:
            set("RWM" + K, b.randomWalkSteps);
            break;
        case BehaviourType::Attraction:
            set("ATT" + K, b.attraction);
            break;
        case BehaviourType::Repulsion:
            set("REP" + K, b.repulsion);
            break;
        case BehaviourType::ColourFollowing:
        case BehaviourType::ColourElusion:
            set("VEL" + K, b.velocity);
            set("CLR" + K, static_cast<int>(b.colour));
            break;
        default:
            break;
        }
        if (indexOf("CLE" + K) >= 0 && isActive(static_cast<std::size_t>(indexOf("CLE" + K)), c)) {
            set("CLE" + K, static_cast<int>(b.emitted));
        } else if (b.emitted != Colour::Off) {
            throw std::invalid_argument("state " + K + " emits a colour, which " + name_ + " cannot");
        }
        if (m.states.size() > 1) {
            set("NumConnections" + K, static_cast<double>(s.transitions.size()));
        }
        for (std::size_t j = 0; j < s.transitions.size(); ++j) {
            const std::string KJ = K + "x" + std::to_string(j);
            const sim::Transition& t = s.transitions[j];
            set("N" + KJ, sim::destinationIndex(static_cast<int>(k), t.destination));
            const Condition& cond = t.condition;
            set("C" + KJ, static_cast<int>(cond.type));
            switch (cond.type) {
            case ConditionType::NeighbourCount:
                set("B" + KJ, cond.threshold);
                set("W" + KJ, cond.steepness);
                break;
            case ConditionType::InvertedNeighbourCount:
                set("BI" + KJ, cond.threshold);
                set("WI" + KJ, cond.steepness);
                break;
            case ConditionType::ColourDetection:
                set("L" + KJ, static_cast<int>(cond.colour));
                [[fallthrough]];
            default:
                set("P" + KJ, cond.probability);
                break;
            }
        }
    }
    if (const std::string p = problem(c); !p.empty()) {
        throw std::invalid_argument("the machine is not in " + name_ + ": " + p);
    }
    return c;
}

std::string ParameterSpace::iraceParameterFile() const {
    std::ostringstream out;
    out << "# " << name_ << " finite-state machines, written by DTF Studio\n";
    out << "# name switch type domain | condition\n";
    for (const Parameter& p : parameters_) {
        out << p.name << " \"" << p.flag << " \" ";
        switch (p.type) {
        case ParameterType::Integer:
            out << "i (" << text(p.lower) << ", ";
            if (p.upperFrom.empty()) {
                out << text(p.upper);
            } else {
                out << '"' << p.upperFrom << (p.upperOffset < 0 ? "-" : "+") << text(std::abs(p.upperOffset))
                    << '"';
            }
            out << ")";
            break;
        case ParameterType::Real:
            out << "r (" << text(p.lower) << ", " << text(p.upper) << ")";
            break;
        case ParameterType::Categorical: {
            out << "c (";
            for (std::size_t i = 0; i < p.values.size(); ++i) {
                const double v = p.values[i];
                out << (i ? ", " : "")
                    << (v == std::floor(v) && p.name.starts_with("VEL") ? text(v) + ".0" : text(v));
            }
            out << ")";
            break;
        }
        }
        for (std::size_t i = 0; i < p.activeWhen.size(); ++i) {
            const ActivationTest& t = p.activeWhen[i];
            out << (i == 0 ? " | " : " & ") << t.parameter;
            if (t.kind == ActivationTest::Kind::GreaterThan) {
                out << " > " << text(t.values[0]);
            } else if (t.values.size() == 1) {
                out << " == " << text(t.values[0]);
            } else {
                out << " %in% c(";
                for (std::size_t j = 0; j < t.values.size(); ++j) {
                    out << (j ? ", " : "") << text(t.values[j]);
                }
                out << ")";
            }
        }
        out << "\n";
    }
    return out.str();
}

} // namespace dtf::core
