// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/Expression.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dtf::core {

/// An irace parameter file that cannot be used; what() names the file, the line and the problem.
class ParameterFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// One parameter of a tuning space: irace's categorical (c), ordinal (o), integer (i) or real (r), with
/// its command-line switch, domain, optional log scale and activation condition.
struct TuningParameter {
    enum class Type { Categorical, Ordinal, Integer, Real };
    std::string name;
    std::string flag; ///< the switch, written before the value ("--rwm0 ")
    Type type = Type::Categorical;
    bool logScale = false;
    std::vector<std::string> values; ///< Categorical and Ordinal, in order
    Expression lower;                ///< Integer and Real: constant or dependent ("NumStates-2")
    Expression upper;
    std::optional<Expression> condition; ///< active only when it is TRUE
    int line = 0;                        ///< where it was read

    bool isNumeric() const { return type == Type::Integer || type == Type::Real; }
    /// A categorical or ordinal with one value, or a numeric with equal constant bounds: irace's fixed.
    bool isFixed() const;
};

/// A configuration: one value per parameter of its space, NA for the inactive ones.
using Configuration = std::vector<Value>;

/// A space of parameters as irace reads it from a parameter file (docs/iterated-frace.md, "Parameter files"):
/// one parameter per line, `name "switch" type (domain) | condition`, `#` comments. Conditions and dependent
/// bounds are R expressions (see Expression). The parameters are kept in file order; order() gives an
/// evaluation order in which every parameter comes after those its condition and bounds refer to.
class TuningSpace {
public:
    /// `source` names the file in messages ("parameters.txt:12: ...").
    static TuningSpace parse(const std::string& text, const std::string& source);
    static TuningSpace load(const std::string& path);

    const std::vector<TuningParameter>& parameters() const { return parameters_; }
    int indexOf(const std::string& name) const;
    const std::vector<int>& order() const { return order_; }
    /// Number of parameters that are not fixed (irace's d).
    int freeCount() const;

    /// Whether parameter i is active, given the values of the parameters it depends on.
    bool isActive(int i, const Configuration& c) const;
    /// The bounds of numeric parameter i given the values it depends on (NaN when they are NA).
    double lowerBound(int i, const Configuration& c) const;
    double upperBound(int i, const Configuration& c) const;
    /// Empty when every active parameter has a value in its domain and every inactive one is NA.
    std::string problem(const Configuration& c) const;

    /// The command line of a configuration: the switch and value of every active parameter, in file
    /// order, as irace passes them to a target runner ("--nstates 2 --s0 4 --att0 3.5 ...").
    std::string commandLine(const Configuration& c, int digits = 4) const;
    /// A value as irace writes it: reals with up to `digits` decimals, no exponent.
    static std::string format(const Value& v, TuningParameter::Type type, int digits);

private:
    Value valueOf(const std::string& name, const Configuration& c) const;

    std::vector<TuningParameter> parameters_;
    std::vector<int> order_;
};

} // namespace dtf::core
