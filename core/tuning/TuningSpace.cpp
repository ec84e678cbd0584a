// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/TuningSpace.h"

#include "base/ReadFile.h"
#include "core/tuning/TextLines.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace dtf::core {

bool TuningParameter::isFixed() const {
    if (!isNumeric()) {
        return values.size() == 1;
    }
    return lower.names().empty() && upper.names().empty() &&
           lower.evaluateWith({}).number == upper.evaluateWith({}).number;
}

namespace {

class LineReader {
public:
    LineReader(const std::string& line, const std::string& where) : s_(line), where_(where) {}

    [[noreturn]] void fail(const std::string& problem) const {
        throw ParameterFileError(where_ + ": " + problem);
    }
    void skip() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) {
            ++i_;
        }
    }
    bool atEnd() {
        skip();
        return i_ >= s_.size();
    }
    char peek() {
        skip();
        return i_ < s_.size() ? s_[i_] : '\0';
    }
    std::string word() {
        skip();
        const std::size_t start = i_;
        while (i_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[i_])) && s_[i_] != '(' &&
               s_[i_] != '"' && s_[i_] != '|') {
            ++i_;
        }
        return s_.substr(start, i_ - start);
    }
    std::string quoted(const char* what) {
        skip();
        if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) {
            fail("expected " + std::string(what) + " in quotes");
        }
        const char q = s_[i_];
        const std::size_t end = s_.find(q, i_ + 1);
        if (end == std::string::npos) {
            fail("unterminated quote in " + std::string(what));
        }
        std::string out = s_.substr(i_ + 1, end - i_ - 1);
        i_ = end + 1;
        return out;
    }
    /// The items of "(a, b, ...)", each trimmed; quotes kept, commas inside quotes or parentheses kept.
    std::vector<std::string> domain() {
        skip();
        if (i_ >= s_.size() || s_[i_] != '(') {
            fail("expected the domain in parentheses, such as (1, 10) or (a, b, c)");
        }
        ++i_;
        std::vector<std::string> items;
        std::string item;
        int depth = 0;
        char quote = 0;
        for (; i_ < s_.size(); ++i_) {
            const char c = s_[i_];
            if (quote != 0) {
                item += c;
                quote = c == quote ? 0 : quote;
            } else if (c == '"' || c == '\'') {
                quote = c;
                item += c;
            } else if (c == '(') {
                ++depth;
                item += c;
            } else if (c == ')' && depth > 0) {
                --depth;
                item += c;
            } else if (c == ')' || (c == ',' && depth == 0)) {
                items.push_back(trim(item));
                item.clear();
                if (c == ')') {
                    ++i_;
                    if (items.size() == 1 && items[0].empty()) {
                        items.clear();
                    }
                    return items;
                }
            } else {
                item += c;
            }
        }
        fail("the domain has no closing ')'");
    }
    std::string rest() {
        skip();
        return s_.substr(i_);
    }

private:
    const std::string& s_;
    std::string where_;
    std::size_t i_ = 0;
};

std::string unquote(const std::string& s) {
    if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) {
        return s.substr(1, s.size() - 2);
    }
    return s;
}

bool isName(const std::string& s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '.' || s[0] == '_')) {
        return false;
    }
    return std::all_of(s.begin(), s.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
    });
}
} // namespace

TuningSpace TuningSpace::parse(const std::string& text, const std::string& source) {
    TuningSpace space;
    std::istringstream in(text);
    std::string raw;
    int lineNumber = 0;
    std::set<std::string> names;
    while (std::getline(in, raw)) {
        ++lineNumber;
        const std::string line = withoutComment(raw);
        const std::string where = source + ":" + std::to_string(lineNumber);
        LineReader r(line, where);
        if (r.atEnd()) {
            continue;
        }
        if (r.peek() == '[') { // irace 4's [global] section: nothing we need
            continue;
        }
        TuningParameter p;
        p.line = lineNumber;
        p.name = r.word();
        if (!isName(p.name)) {
            r.fail("\"" + p.name +
                   "\" is not a parameter name (letters, digits, '_' and '.', not starting with a digit)");
        }
        if (!names.insert(p.name).second) {
            r.fail("parameter " + p.name + " is defined twice");
        }
        p.flag = r.quoted("the switch");
        std::string type = r.word();
        if (type.size() > 4 && type.substr(type.size() - 4) == ",log") {
            p.logScale = true;
            type = type.substr(0, type.size() - 4);
        }
        if (type == "c") {
            p.type = TuningParameter::Type::Categorical;
        } else if (type == "o") {
            p.type = TuningParameter::Type::Ordinal;
        } else if (type == "i") {
            p.type = TuningParameter::Type::Integer;
        } else if (type == "r") {
            p.type = TuningParameter::Type::Real;
        } else {
            r.fail("parameter " + p.name + ": unknown type \"" + type + "\" (c, o, i, r, i,log or r,log)");
        }
        if (p.logScale && !p.isNumeric()) {
            r.fail("parameter " + p.name + ": only i and r parameters can have a log scale");
        }
        const std::vector<std::string> domain = r.domain();
        if (domain.empty()) {
            r.fail("parameter " + p.name + ": empty domain");
        }
        if (p.isNumeric()) {
            if (domain.size() != 2) {
                r.fail("parameter " + p.name + ": a numeric domain is (lower, upper), not " +
                       std::to_string(domain.size()) + " values");
            }
            try {
                p.lower = Expression::parse(unquote(domain[0]));
                p.upper = Expression::parse(unquote(domain[1]));
            } catch (const ExpressionError& e) {
                r.fail("parameter " + p.name + ": bound " + e.what());
            }
            if (p.lower.names().empty() && p.upper.names().empty()) {
                const Value lo = p.lower.evaluateWith({}), hi = p.upper.evaluateWith({});
                if (lo.kind != Value::Kind::Number || hi.kind != Value::Kind::Number) {
                    r.fail("parameter " + p.name + ": the bounds must be numbers");
                }
                if (lo.number >= hi.number) {
                    r.fail("parameter " + p.name + ": empty domain (lower bound " + lo.str() +
                           (lo.number == hi.number ? " equals" : " is above") + " the upper bound " +
                           hi.str() + ")");
                }
                if (p.type == TuningParameter::Type::Integer &&
                    (lo.number != std::floor(lo.number) || hi.number != std::floor(hi.number))) {
                    r.fail("parameter " + p.name + ": integer bounds must be integers");
                }
                if (p.logScale && lo.number <= 0.0) {
                    r.fail("parameter " + p.name + ": a log scale needs a positive lower bound");
                }
            }
        } else {
            std::set<std::string> seen;
            for (const std::string& v : domain) {
                const std::string value = unquote(v);
                if (value.empty()) {
                    r.fail("parameter " + p.name + ": empty value in the domain");
                }
                if (!seen.insert(value).second) {
                    r.fail("parameter " + p.name + ": value \"" + value + "\" appears twice");
                }
                p.values.push_back(value);
            }
        }
        if (!r.atEnd()) {
            std::string tail = r.rest();
            if (tail[0] != '|') {
                r.fail("parameter " + p.name + ": unexpected \"" + tail +
                       "\" after the domain (a condition starts with |)");
            }
            tail = trim(tail.substr(1));
            if (tail.empty()) {
                r.fail("parameter " + p.name + ": empty condition after |");
            }
            try {
                p.condition = Expression::parse(tail);
            } catch (const ExpressionError& e) {
                r.fail("parameter " + p.name + ": condition " + e.what());
            }
        }
        space.parameters_.push_back(std::move(p));
    }
    if (space.parameters_.empty()) {
        throw ParameterFileError(source + ": no parameters");
    }
    // Every name a condition or bound refers to must be a parameter; then a topological order.
    const int n = static_cast<int>(space.parameters_.size());
    std::vector<std::vector<int>> dependsOn(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const TuningParameter& p = space.parameters_[static_cast<std::size_t>(i)];
        std::vector<const Expression*> expressions{&p.lower, &p.upper};
        if (p.condition) {
            expressions.push_back(&*p.condition);
        }
        for (const Expression* e : expressions) {
            for (const std::string& name : e->names()) {
                const int j = space.indexOf(name);
                if (j < 0) {
                    throw ParameterFileError(source + ":" + std::to_string(p.line) + ": parameter " + p.name +
                                             ": \"" + name + "\" in \"" + e->text() +
                                             "\" is not a parameter");
                }
                if (j == i) {
                    throw ParameterFileError(source + ":" + std::to_string(p.line) + ": parameter " + p.name +
                                             " depends on itself");
                }
                dependsOn[static_cast<std::size_t>(i)].push_back(j);
            }
        }
    }
    std::vector<int> state(static_cast<std::size_t>(n), 0); // 0 new, 1 visiting, 2 done
    const std::function<void(int)> visit = [&](int i) {
        if (state[static_cast<std::size_t>(i)] == 2) {
            return;
        }
        if (state[static_cast<std::size_t>(i)] == 1) {
            const TuningParameter& p = space.parameters_[static_cast<std::size_t>(i)];
            throw ParameterFileError(source + ":" + std::to_string(p.line) + ": parameter " + p.name +
                                     " is part of a cycle of conditions");
        }
        state[static_cast<std::size_t>(i)] = 1;
        for (int j : dependsOn[static_cast<std::size_t>(i)]) {
            visit(j);
        }
        state[static_cast<std::size_t>(i)] = 2;
        space.order_.push_back(i);
    };
    for (int i = 0; i < n; ++i) {
        visit(i);
    }
    return space;
}

TuningSpace TuningSpace::load(const std::string& path) {
    const std::optional<std::string> text = base::readFile(path);
    if (!text) {
        throw ParameterFileError(path + ": cannot be read");
    }
    return parse(*text, path);
}

int TuningSpace::indexOf(const std::string& name) const {
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        if (parameters_[i].name == name) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

int TuningSpace::freeCount() const {
    return static_cast<int>(std::count_if(parameters_.begin(), parameters_.end(),
                                          [](const TuningParameter& p) { return !p.isFixed(); }));
}

Value TuningSpace::valueOf(const std::string& name, const Configuration& c) const {
    const int i = indexOf(name);
    return i < 0 || static_cast<std::size_t>(i) >= c.size() ? Value::na() : c[static_cast<std::size_t>(i)];
}

bool TuningSpace::isActive(int i, const Configuration& c) const {
    const TuningParameter& p = parameters_[static_cast<std::size_t>(i)];
    if (!p.condition) {
        return true;
    }
    return isTrue(p.condition->evaluate([&](const std::string& n) { return valueOf(n, c); }));
}

double TuningSpace::lowerBound(int i, const Configuration& c) const {
    const Value v = parameters_[static_cast<std::size_t>(i)].lower.evaluate(
        [&](const std::string& n) { return valueOf(n, c); });
    return v.kind == Value::Kind::Number ? v.number : std::numeric_limits<double>::quiet_NaN();
}

double TuningSpace::upperBound(int i, const Configuration& c) const {
    const Value v = parameters_[static_cast<std::size_t>(i)].upper.evaluate(
        [&](const std::string& n) { return valueOf(n, c); });
    return v.kind == Value::Kind::Number ? v.number : std::numeric_limits<double>::quiet_NaN();
}

std::string TuningSpace::problem(const Configuration& c) const {
    if (c.size() != parameters_.size()) {
        return "a configuration has " + std::to_string(c.size()) + " values for " +
               std::to_string(parameters_.size()) + " parameters";
    }
    for (int i : order_) {
        const TuningParameter& p = parameters_[static_cast<std::size_t>(i)];
        const Value& v = c[static_cast<std::size_t>(i)];
        const bool active = isActive(i, c);
        if (active == v.isNa()) {
            return p.name + (active ? " is active but has no value" : " is inactive but has a value");
        }
        if (!active) {
            continue;
        }
        if (p.isNumeric()) {
            const double lo = lowerBound(i, c), hi = upperBound(i, c);
            if (v.kind != Value::Kind::Number || !(v.number >= lo && v.number <= hi) ||
                (p.type == TuningParameter::Type::Integer && v.number != std::floor(v.number))) {
                return p.name + " = " + v.str() + " is outside its domain";
            }
        } else if (v.kind != Value::Kind::Text ||
                   std::find(p.values.begin(), p.values.end(), v.text) == p.values.end()) {
            return p.name + " = " + v.str() + " is not one of its values";
        }
    }
    return "";
}

std::string TuningSpace::format(const Value& v, TuningParameter::Type type, int digits) {
    if (v.kind != Value::Kind::Number) {
        return v.str();
    }
    if (type == TuningParameter::Type::Integer) {
        return std::to_string(static_cast<long long>(v.number));
    }
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(digits);
    s << v.number;
    std::string out = s.str();
    if (out.find('.') != std::string::npos) { // no trailing zeros: 0.5000 -> 0.5, 2.0000 -> 2
        out.erase(out.find_last_not_of('0') + 1);
        if (out.back() == '.') {
            out.pop_back();
        }
    }
    return out == "-0" ? "0" : out;
}

std::string TuningSpace::commandLine(const Configuration& c, int digits) const {
    std::string out;
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
        const Value& v = c[i];
        if (v.isNa()) {
            continue;
        }
        const TuningParameter& p = parameters_[i];
        if (!out.empty()) {
            out += ' ';
        }
        out += p.flag + format(v, p.type, digits);
    }
    return out;
}

} // namespace dtf::core
