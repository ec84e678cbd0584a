// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/control/StateMachine.h"
#include "sim/random/RandomGenerator.h"

#include <string>
#include <vector>

namespace dtf::core {

enum class ParameterType { Integer, Real, Categorical };

/// One test of a parameter's activation condition: `parameter > value` or `parameter in {values}`. A
/// test on a parameter that is itself inactive is false.
struct ActivationTest {
    enum class Kind { GreaterThan, OneOf };
    std::string parameter;
    Kind kind = Kind::OneOf;
    std::vector<double> values;
};

/// One parameter of a module set's machines, as irace sees it (automode-reference.md §2.5).
struct Parameter {
    std::string name; ///< irace's name, e.g. "RWM0", "N1x2"
    std::string flag; ///< the FSM-string switch, e.g. "--rwm0" (several parameters may share one)
    ParameterType type = ParameterType::Integer;
    double lower = 0.0; ///< Integer and Real
    double upper = 0.0;
    std::vector<double> values; ///< Categorical: the allowed (numeric) values
    /// A dependent upper bound: when set, upper = value of this parameter + upperOffset.
    std::string upperFrom;
    double upperOffset = 0.0;
    std::vector<ActivationTest> activeWhen; ///< all must hold
};

/// The space of valid machines of one module set, as data: every parameter with its type, domain and
/// activation condition, listed so that a condition refers only to parameters before it. The optimiser
/// samples and races points of this space; toMachine() turns a point into a machine.
class ParameterSpace {
public:
    /// A point: one value per parameter, in parameters() order; NaN for an inactive one.
    using Configuration = std::vector<double>;

    /// TuttiFrutti (design): behaviours 0, 1, 4, 5, 8, 9 with LED colours, conditions 0-5 and 7.
    static ParameterSpace tuttiFrutti();
    /// Chocolate (the manual baseline): behaviours 0-5, conditions 0-5, no colours.
    static ParameterSpace chocolate();

    const std::string& name() const { return name_; }
    const std::vector<Parameter>& parameters() const { return parameters_; }
    /// Index of the parameter with this irace name, or -1.
    int indexOf(const std::string& name) const;

    /// Whether parameter i is active given the values of the parameters before it.
    bool isActive(std::size_t i, const Configuration& c) const;
    /// The bounds of parameter i given the values before it (the dependent destination bound).
    double upperBound(std::size_t i, const Configuration& c) const;
    /// A configuration drawn uniformly, parameter by parameter (irace's first-iteration sampling).
    Configuration sample(sim::RandomGenerator& rng) const;
    /// Empty when c is a valid point of the space, else which parameter is wrong.
    std::string problem(const Configuration& c) const;

    sim::StateMachine toMachine(const Configuration& c) const;
    /// The point of a machine of this module set (throws std::invalid_argument for one outside it).
    Configuration fromMachine(const sim::StateMachine& m) const;

    /// The space in irace's parameter-file syntax (name, "switch ", type, domain, | condition).
    std::string iraceParameterFile() const;

private:
    std::string name_;
    std::vector<Parameter> parameters_;
};

} // namespace dtf::core
