// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/Expression.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

namespace dtf::core {

std::string Value::str() const {
    switch (kind) {
    case Kind::Na:
        return "NA";
    case Kind::Logical:
        return number != 0.0 ? "TRUE" : "FALSE";
    case Kind::Text:
        return text;
    case Kind::Number: {
        std::ostringstream s;
        s.precision(15);
        s << number;
        return s.str();
    }
    }
    return "NA";
}

bool isTrue(const Value& v) {
    return (v.kind == Value::Kind::Logical || v.kind == Value::Kind::Number) && v.number != 0.0;
}

struct Expression::Node {
    enum class Op {
        Constant,
        Name,
        Vector,
        Not,
        Negate,
        And,
        Or,
        In,
        Eq,
        Ne,
        Lt,
        Gt,
        Le,
        Ge,
        Add,
        Sub,
        Mul,
        Div,
        Mod,
        Call
    };
    Op op = Op::Constant;
    std::string function; // Call: as.numeric, min, max, round, floor, ceiling, trunc, abs
    Value constant;
    int name = -1; // index into names_
    std::vector<std::shared_ptr<const Node>> children;
};

namespace {
using Node = Expression::Node;
using NodePtr = std::shared_ptr<const Node>;

class Parser {
public:
    Parser(const std::string& text, std::vector<std::string>& names) : s_(text), names_(names) {}

    NodePtr parseAll() {
        NodePtr n = orExpr();
        skip();
        if (i_ != s_.size()) {
            fail("unexpected '" + std::string(1, s_[i_]) + "'");
        }
        return n;
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw ExpressionError("in \"" + s_ + "\" at character " + std::to_string(i_ + 1) + ": " + what);
    }
    void skip() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) {
            ++i_;
        }
    }
    bool take(const std::string& token) {
        skip();
        if (s_.compare(i_, token.size(), token) == 0) {
            i_ += token.size();
            return true;
        }
        return false;
    }
    static NodePtr make(Node::Op op, std::vector<NodePtr> children) {
        auto n = std::make_shared<Node>();
        n->op = op;
        n->children = std::move(children);
        return n;
    }

    NodePtr orExpr() {
        NodePtr left = andExpr();
        for (;;) {
            if (take("||") || take("|")) {
                left = make(Node::Op::Or, {left, andExpr()});
            } else {
                return left;
            }
        }
    }
    NodePtr andExpr() {
        NodePtr left = notExpr();
        for (;;) {
            if (take("&&") || take("&")) {
                left = make(Node::Op::And, {left, notExpr()});
            } else {
                return left;
            }
        }
    }
    NodePtr notExpr() {
        skip();
        if (i_ < s_.size() && s_[i_] == '!' && (i_ + 1 >= s_.size() || s_[i_ + 1] != '=')) {
            ++i_;
            return make(Node::Op::Not, {notExpr()});
        }
        return comparison();
    }
    NodePtr comparison() {
        NodePtr left = sum();
        static const std::pair<const char*, Node::Op> ops[] = {
            {"%in%", Node::Op::In}, {"==", Node::Op::Eq}, {"!=", Node::Op::Ne}, {"<=", Node::Op::Le},
            {">=", Node::Op::Ge},   {"<", Node::Op::Lt},  {">", Node::Op::Gt}};
        for (const auto& [token, op] : ops) {
            if (take(token)) {
                return make(op, {left, sum()});
            }
        }
        return left;
    }
    NodePtr sum() {
        NodePtr left = product();
        for (;;) {
            if (take("+")) {
                left = make(Node::Op::Add, {left, product()});
            } else if (take("-")) {
                left = make(Node::Op::Sub, {left, product()});
            } else {
                return left;
            }
        }
    }
    NodePtr product() {
        NodePtr left = unary();
        for (;;) {
            if (take("%%")) {
                left = make(Node::Op::Mod, {left, unary()});
            } else if (take("*")) {
                left = make(Node::Op::Mul, {left, unary()});
            } else if (take("/")) {
                left = make(Node::Op::Div, {left, unary()});
            } else {
                return left;
            }
        }
    }
    NodePtr unary() {
        if (take("-")) {
            return make(Node::Op::Negate, {unary()});
        }
        if (take("+")) {
            return unary();
        }
        return primary();
    }
    NodePtr primary() {
        skip();
        if (i_ >= s_.size()) {
            fail("expected a value, a name or '('");
        }
        const char c = s_[i_];
        if (c == '(') {
            ++i_;
            NodePtr n = orExpr();
            if (!take(")")) {
                fail("expected ')'");
            }
            return n;
        }
        if (c == '"' || c == '\'') {
            const std::size_t end = s_.find(c, i_ + 1);
            if (end == std::string::npos) {
                fail("unterminated text");
            }
            auto n = std::make_shared<Node>();
            n->constant = Value::of(s_.substr(i_ + 1, end - i_ - 1));
            i_ = end + 1;
            return n;
        }
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            double v = 0.0;
            const auto [end, ec] = std::from_chars(s_.data() + i_, s_.data() + s_.size(), v);
            if (ec != std::errc()) {
                fail("expected a number");
            }
            i_ = static_cast<std::size_t>(end - s_.data());
            auto n = std::make_shared<Node>();
            n->constant = Value::of(v);
            return n;
        }
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            const std::size_t start = i_;
            while (i_ < s_.size() &&
                   (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == '.')) {
                ++i_;
            }
            const std::string word = s_.substr(start, i_ - start);
            if (word == "TRUE" || word == "FALSE") {
                auto n = std::make_shared<Node>();
                n->constant = Value::logical(word == "TRUE");
                return n;
            }
            if (word == "NA") {
                return std::make_shared<Node>();
            }
            static const char* const functions[] = {"as.numeric", "as.integer", "min",   "max", "round",
                                                    "floor",      "ceiling",    "trunc", "abs"};
            if (std::find(std::begin(functions), std::end(functions), word) != std::end(functions) &&
                take("(")) {
                std::vector<NodePtr> args;
                do {
                    args.push_back(orExpr());
                } while (take(","));
                if (!take(")")) {
                    fail("expected ',' or ')' after the arguments of " + word);
                }
                auto call = std::make_shared<Node>();
                call->op = Node::Op::Call;
                call->function = word;
                call->children = std::move(args);
                return call;
            }
            if (word == "c" && take("(")) {
                std::vector<NodePtr> items;
                if (!take(")")) {
                    do {
                        items.push_back(orExpr());
                    } while (take(","));
                    if (!take(")")) {
                        fail("expected ',' or ')' in c(...)");
                    }
                }
                return make(Node::Op::Vector, std::move(items));
            }
            auto n = std::make_shared<Node>();
            n->op = Node::Op::Name;
            const auto it = std::find(names_.begin(), names_.end(), word);
            n->name = static_cast<int>(it - names_.begin());
            if (it == names_.end()) {
                names_.push_back(word);
            }
            return n;
        }
        fail("unexpected '" + std::string(1, c) + "'");
    }

    const std::string& s_;
    std::vector<std::string>& names_;
    std::size_t i_ = 0;
};

/// R's comparison of two scalars: NA if either is NA; numbers (and logicals) as numbers; else as texts.
Value compare(Node::Op op, const Value& a, const Value& b) {
    if (a.isNa() || b.isNa()) {
        return Value::na();
    }
    int order = 0;
    if (a.kind != Value::Kind::Text && b.kind != Value::Kind::Text) {
        order = a.number < b.number ? -1 : (a.number > b.number ? 1 : 0);
    } else {
        const std::string x = a.str(), y = b.str();
        order = x < y ? -1 : (x > y ? 1 : 0);
    }
    switch (op) {
    case Node::Op::Eq:
        return Value::logical(order == 0);
    case Node::Op::Ne:
        return Value::logical(order != 0);
    case Node::Op::Lt:
        return Value::logical(order < 0);
    case Node::Op::Gt:
        return Value::logical(order > 0);
    case Node::Op::Le:
        return Value::logical(order <= 0);
    case Node::Op::Ge:
        return Value::logical(order >= 0);
    default:
        return Value::na();
    }
}

/// The number a value stands for (a categorical value "3" included), or false.
bool numericValue(const Value& v, double& out) {
    if (v.kind == Value::Kind::Number || v.kind == Value::Kind::Logical) {
        out = v.number;
        return true;
    }
    if (v.kind == Value::Kind::Text) {
        const auto [p, ec] = std::from_chars(v.text.data(), v.text.data() + v.text.size(), out);
        return ec == std::errc() && p == v.text.data() + v.text.size();
    }
    return false;
}

Value evaluateNode(const Node& n, const std::vector<Value>& names, std::vector<Value>* vector = nullptr) {
    switch (n.op) {
    case Node::Op::Constant:
        return n.constant;
    case Node::Op::Name:
        return names[static_cast<std::size_t>(n.name)];
    case Node::Op::Vector:
        if (vector != nullptr) {
            for (const auto& c : n.children) {
                vector->push_back(evaluateNode(*c, names));
            }
        }
        return n.children.size() == 1 ? evaluateNode(*n.children[0], names) : Value::na();
    case Node::Op::Not: {
        const Value v = evaluateNode(*n.children[0], names);
        return v.isNa() || v.kind == Value::Kind::Text ? Value::na() : Value::logical(v.number == 0.0);
    }
    case Node::Op::Negate: {
        const Value v = evaluateNode(*n.children[0], names);
        return v.kind == Value::Kind::Number ? Value::of(-v.number) : Value::na();
    }
    case Node::Op::And:
    case Node::Op::Or: {
        // R's three-valued logic: FALSE & NA is FALSE, TRUE | NA is TRUE.
        const Value a = evaluateNode(*n.children[0], names), b = evaluateNode(*n.children[1], names);
        const auto truth = [](const Value& v) {
            return v.isNa() || v.kind == Value::Kind::Text ? -1 : (v.number != 0.0);
        };
        const int x = truth(a), y = truth(b);
        if (n.op == Node::Op::And) {
            if (x == 0 || y == 0) {
                return Value::logical(false);
            }
            return x == 1 && y == 1 ? Value::logical(true) : Value::na();
        }
        if (x == 1 || y == 1) {
            return Value::logical(true);
        }
        return x == 0 && y == 0 ? Value::logical(false) : Value::na();
    }
    case Node::Op::In: {
        const Value a = evaluateNode(*n.children[0], names);
        std::vector<Value> set;
        if (n.children[1]->op == Node::Op::Vector) {
            evaluateNode(*n.children[1], names, &set);
        } else {
            set.push_back(evaluateNode(*n.children[1], names));
        }
        // %in% is match(): never NA; NA %in% c(NA) would be TRUE, irrelevant here.
        if (a.isNa()) {
            return Value::logical(false);
        }
        for (const Value& v : set) {
            if (isTrue(compare(Node::Op::Eq, a, v))) {
                return Value::logical(true);
            }
        }
        return Value::logical(false);
    }
    case Node::Op::Add:
    case Node::Op::Sub:
    case Node::Op::Mul:
    case Node::Op::Mod:
    case Node::Op::Div: {
        const Value a = evaluateNode(*n.children[0], names), b = evaluateNode(*n.children[1], names);
        double x = 0.0, y = 0.0;
        if (!numericValue(a, x) || !numericValue(b, y)) {
            return Value::na();
        }
        switch (n.op) {
        case Node::Op::Add:
            return Value::of(x + y);
        case Node::Op::Sub:
            return Value::of(x - y);
        case Node::Op::Mul:
            return Value::of(x * y);
        case Node::Op::Mod:
            return Value::of(x - y * std::floor(x / y)); // R's %%: the sign of the divisor
        default:
            return Value::of(x / y);
        }
    }
    case Node::Op::Call: {
        std::vector<double> args;
        for (const auto& c : n.children) {
            double x = 0.0;
            if (!numericValue(evaluateNode(*c, names), x)) {
                return Value::na();
            }
            args.push_back(x);
        }
        const std::string& f = n.function;
        if (f == "min" || f == "max") {
            return Value::of(f == "min" ? *std::min_element(args.begin(), args.end())
                                        : *std::max_element(args.begin(), args.end()));
        }
        if (args.size() != 1) {
            return Value::na();
        }
        const double x = args[0];
        if (f == "round") {
            return Value::of(std::nearbyint(x)); // R rounds half to even
        }
        if (f == "floor") {
            return Value::of(std::floor(x));
        }
        if (f == "ceiling") {
            return Value::of(std::ceil(x));
        }
        if (f == "trunc" || f == "as.integer") {
            return Value::of(std::trunc(x));
        }
        if (f == "abs") {
            return Value::of(std::abs(x));
        }
        return Value::of(x); // as.numeric
    }
    default:
        return compare(n.op, evaluateNode(*n.children[0], names), evaluateNode(*n.children[1], names));
    }
}
} // namespace

Expression Expression::parse(const std::string& text) {
    Expression e;
    e.text_ = text;
    Parser p(text, e.names_);
    e.root_ = p.parseAll();
    return e;
}

Value Expression::evaluateWith(const std::vector<Value>& values) const {
    return root_ ? evaluateNode(*root_, values) : Value::na();
}

} // namespace dtf::core
