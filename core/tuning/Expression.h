// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dtf::core {

/// A value of a parameter or of an expression: a number, a text (categorical and ordinal values are
/// texts, as in irace), a truth value, or NA (an inactive parameter).
struct Value {
    enum class Kind { Na, Number, Text, Logical };
    Kind kind = Kind::Na;
    double number = 0.0; ///< Number, and Logical as 0/1
    std::string text;

    static Value na() { return {}; }
    static Value of(double v) { return {Kind::Number, v, {}}; }
    static Value of(std::string t) { return {Kind::Text, 0.0, std::move(t)}; }
    static Value logical(bool b) { return {Kind::Logical, b ? 1.0 : 0.0, {}}; }
    bool isNa() const { return kind == Kind::Na; }
    bool operator==(const Value&) const = default;
    /// As R prints it: 8 -> "8", 0.25 -> "0.25", TRUE, NA.
    std::string str() const;
};

class ExpressionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// An R expression as irace parameter files write them in conditions and dependent bounds:
/// numbers, "texts", names of parameters, c(...), %in%, == != < > <= >= , & | && || !, + - * /, and
/// parentheses; %% and the functions as.numeric, as.integer, min, max, round, floor, ceiling, trunc, abs.
/// Comparisons follow R: numbers compare as numbers, a number and a text as texts; NA propagates, and a
/// condition that comes out NA counts as false.
class Expression {
public:
    /// Throws ExpressionError naming the position and what was expected.
    static Expression parse(const std::string& text);

    /// The names of the parameters it refers to.
    const std::vector<std::string>& names() const { return names_; }
    const std::string& text() const { return text_; }

    /// Evaluates with `lookup(name)` giving each name's value.
    template <typename Lookup>
    Value evaluate(const Lookup& lookup) const {
        std::vector<Value> values;
        values.reserve(names_.size());
        for (const std::string& n : names_) {
            values.push_back(lookup(n));
        }
        return evaluateWith(values);
    }
    /// values[i] is the value of names()[i].
    Value evaluateWith(const std::vector<Value>& values) const;

    struct Node;

private:
    std::shared_ptr<const Node> root_;
    std::vector<std::string> names_;
    std::string text_;
};

/// R's truth of a condition's value: TRUE only; FALSE and NA are false.
bool isTrue(const Value& v);

} // namespace dtf::core
