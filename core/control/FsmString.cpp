// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/control/FsmString.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

namespace dtf::core {

using sim::Behaviour;
using sim::BehaviourType;
using sim::Colour;
using sim::Condition;
using sim::ConditionType;
using sim::StateMachine;

namespace {

struct Token {
    std::string flag; // without the leading "--"
    std::string value;
    bool used = false;
};

[[noreturn]] void fail(const std::string& message) {
    throw FsmStringError("FSM string: " + message);
}

/// The flags a machine may carry, by family: "nstates"; per state K; per transition KxJ.
bool isKnownFlag(const std::string& flag) {
    static const char* const stateFamilies[] = {"s", "rwm", "att", "rep", "vel", "cle", "clr", "n"};
    static const char* const transitionFamilies[] = {"n", "c", "p", "w", "l"};
    if (flag == "nstates") {
        return true;
    }
    const auto digits = [](std::string_view s) {
        return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
    };
    for (const char* f : transitionFamilies) {
        const std::string_view p(f);
        if (flag.starts_with(p)) {
            const std::string_view rest = std::string_view(flag).substr(p.size());
            const auto x = rest.find('x');
            if (x != std::string_view::npos && digits(rest.substr(0, x)) && digits(rest.substr(x + 1))) {
                return true;
            }
        }
    }
    for (const char* f : stateFamilies) {
        const std::string_view p(f);
        if (flag.starts_with(p) && digits(std::string_view(flag).substr(p.size()))) {
            return true;
        }
    }
    return false;
}

class Reader {
public:
    explicit Reader(std::string_view text) {
        std::vector<std::string> words;
        std::size_t i = 0;
        while (i < text.size()) {
            while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) {
                ++i;
            }
            const std::size_t start = i;
            while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) {
                ++i;
            }
            if (i > start) {
                words.emplace_back(text.substr(start, i - start));
            }
        }
        if (words.empty()) {
            fail("empty: expected \"--nstates N --s0 ...\"");
        }
        for (std::size_t k = 0; k < words.size(); k += 2) { // flag, value
            const std::string& w = words[k];
            if (!w.starts_with("--") || w.size() == 2) {
                fail("unexpected '" + w + "': expected a flag such as --s0");
            }
            const std::string flag = w.substr(2);
            if (!isKnownFlag(flag)) {
                fail("unknown flag " + w);
            }
            if (k + 1 == words.size() || words[k + 1].starts_with("--")) {
                fail(w + " has no value");
            }
            if (tokens_.count(flag) != 0) {
                fail(w + " is given twice");
            }
            tokens_[flag] = {flag, words[k + 1]};
        }
    }

    const Token* find(const std::string& flag) const {
        const auto it = tokens_.find(flag);
        return it == tokens_.end() ? nullptr : &it->second;
    }

    /// The raw value of a required flag.
    const Token& require(const std::string& flag, const std::string& what) const {
        const Token* t = find(flag);
        if (t == nullptr) {
            fail("missing --" + flag + " (" + what + ")");
        }
        return *t;
    }

    static double real(const Token& t, const std::string& what) {
        double v = 0.0;
        const char* first = t.value.data();
        const char* last = first + t.value.size();
        const auto [end, ec] = std::from_chars(first, last, v);
        if (ec != std::errc() || end != last || !std::isfinite(v)) {
            fail("--" + t.flag + " " + t.value + ": " + what + " must be a number");
        }
        return v;
    }

    static int integer(const Token& t, const std::string& what) {
        const double v = real(t, what);
        if (v != std::floor(v) || std::abs(v) > 1e9) {
            fail("--" + t.flag + " " + t.value + ": " + what + " must be an integer");
        }
        return static_cast<int>(v);
    }

    static int integerIn(const Token& t, const std::string& what, int lo, int hi) {
        const int v = integer(t, what);
        if (v < lo || v > hi) {
            fail("--" + t.flag + " " + t.value + ": " + what + " must be in " + std::to_string(lo) + ".." +
                 std::to_string(hi));
        }
        return v;
    }

    static double realIn(const Token& t, const std::string& what, double lo, double hi, const char* range) {
        const double v = real(t, what);
        if (v < lo || v > hi) {
            fail("--" + t.flag + " " + t.value + ": " + what + " must be in " + range);
        }
        return v;
    }

private:
    std::map<std::string, Token> tokens_;
};

Colour emittedColour(const Token& t, const std::string& what) {
    const int code = Reader::integer(t, what);
    if (code != 0 && code != 4 && code != 5 && code != 6) {
        fail("--" + t.flag + " " + t.value + ": " + what +
             " must be 0 (off), 4 (yellow), 5 (magenta) or 6 (cyan)");
    }
    return static_cast<Colour>(code);
}

Colour perceivedColour(const Token& t, const std::string& what) {
    return static_cast<Colour>(
        Reader::integerIn(t, what + " (1 green, 2 blue, 3 red, 4 yellow, 5 magenta, 6 cyan)", 1, 6));
}

Behaviour readBehaviour(const Reader& r, int k) {
    const std::string K = std::to_string(k);
    const std::string where = "state " + K;
    const Token& s = r.require("s" + K, where + "'s behaviour");
    const int id = Reader::integer(s, where + "'s behaviour");
    const auto type = sim::behaviourTypeFromId(id);
    if (!type) {
        fail("--s" + K + " " + s.value + ": " + where +
             ": unknown behaviour id (0 exploration, 1 stop, 2 phototaxis, 3 anti-phototaxis, 4 attraction, "
             "5 repulsion, 8 color-following, 9 color-elusion)");
    }
    Behaviour b;
    b.type = *type;
    const std::string name(sim::behaviourName(b.type));
    switch (b.type) {
    case BehaviourType::Exploration:
        b.randomWalkSteps =
            Reader::integerIn(r.require("rwm" + K, where + ": " + name + "'s rwm"), where + ": rwm", 1, 100);
        break;
    case BehaviourType::Attraction:
        b.attraction = Reader::realIn(r.require("att" + K, where + ": " + name + "'s att"), where + ": att",
                                      1, 5, "[1, 5]");
        break;
    case BehaviourType::Repulsion:
        b.repulsion = Reader::realIn(r.require("rep" + K, where + ": " + name + "'s rep"), where + ": rep", 1,
                                     5, "[1, 5]");
        break;
    case BehaviourType::ColourFollowing:
    case BehaviourType::ColourElusion: {
        const Token& vel = r.require("vel" + K, where + ": " + name + "'s vel");
        b.velocity = Reader::real(vel, where + ": vel");
        if (b.velocity <= 0.0) {
            fail("--vel" + K + " " + vel.value + ": " + where + ": vel must be positive");
        }
        b.colour = perceivedColour(r.require("clr" + K, where + ": " + name + "'s colour"), where + ": clr");
        break;
    }
    case BehaviourType::Stop:
    case BehaviourType::Phototaxis:
    case BehaviourType::AntiPhototaxis:
        break;
    }
    if (b.type != BehaviourType::Phototaxis && b.type != BehaviourType::AntiPhototaxis) {
        if (const Token* cle = r.find("cle" + K)) {
            b.emitted = emittedColour(*cle, where + ": cle");
        }
    }
    return b;
}

sim::Transition readTransition(const Reader& r, int k, int j, int states) {
    const std::string KJ = std::to_string(k) + "x" + std::to_string(j);
    const std::string where = "state " + std::to_string(k) + ", transition " + std::to_string(j);
    sim::Transition t;
    const Token& n = r.require("n" + KJ, where + "'s destination");
    const int index = Reader::integer(n, where + ": destination index");
    if (index < 0 || index > states - 2) {
        fail("--n" + KJ + " " + n.value + ": " + where + ": destination index must be in 0.." +
             std::to_string(states - 2) + " (the other states, in order, skipping state " +
             std::to_string(k) + ")");
    }
    t.destination = sim::destinationFromIndex(k, index);
    const Token& c = r.require("c" + KJ, where + "'s condition");
    const auto type = sim::conditionTypeFromId(Reader::integer(c, where + ": condition"));
    if (!type) {
        fail("--c" + KJ + " " + c.value + ": " + where +
             ": unknown condition id (0 black-floor, 1 gray-floor, 2 white-floor, 3 neighbor-count, "
             "4 inverted-neighbor-count, 5 fixed-probability, 7 color-detection)");
    }
    Condition& cond = t.condition;
    cond.type = *type;
    const std::string name(sim::conditionName(cond.type));
    switch (cond.type) {
    case ConditionType::NeighbourCount:
    case ConditionType::InvertedNeighbourCount:
        cond.threshold = Reader::integerIn(r.require("p" + KJ, where + ": " + name + "'s threshold"),
                                           where + ": the neighbour threshold", 1, 10);
        cond.steepness = Reader::realIn(r.require("w" + KJ, where + ": " + name + "'s steepness"),
                                        where + ": the steepness", 0, 20, "[0, 20]");
        break;
    case ConditionType::ColourDetection:
        cond.colour = perceivedColour(r.require("l" + KJ, where + ": " + name + "'s colour"), where + ": l");
        [[fallthrough]];
    case ConditionType::BlackFloor:
    case ConditionType::GrayFloor:
    case ConditionType::WhiteFloor:
    case ConditionType::FixedProbability:
        cond.probability = Reader::realIn(r.require("p" + KJ, where + ": " + name + "'s probability"),
                                          where + ": the probability", 0, 1, "[0, 1]");
        break;
    }
    return t;
}

/// Shortest decimal text that reads back to exactly v.
std::string number(double v) {
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, ec == std::errc() ? end : buffer);
}

} // namespace

StateMachine parseFsmString(std::string_view text) {
    const Reader r(text);
    const int states = Reader::integerIn(r.require("nstates", "the number of states"), "the number of states",
                                         1, StateMachine::kMaxStates);
    StateMachine m;
    for (int k = 0; k < states; ++k) {
        sim::State s;
        s.behaviour = readBehaviour(r, k);
        if (states > 1) {
            const std::string K = std::to_string(k);
            const int count = Reader::integerIn(r.require("n" + K, "state " + K + "'s number of transitions"),
                                                "state " + K + ": the number of transitions", 1,
                                                StateMachine::kMaxTransitions);
            for (int j = 0; j < count; ++j) {
                s.transitions.push_back(readTransition(r, k, j, states));
            }
        }
        m.states.push_back(std::move(s));
    }
    if (const std::string p = m.problem(); !p.empty()) {
        fail(p); // cannot happen for what the checks above let through; kept as a safety net
    }
    return m;
}

std::string formatFsmString(const StateMachine& m) {
    if (const std::string p = m.problem(); !p.empty()) {
        throw std::invalid_argument("cannot write an invalid machine: " + p);
    }
    std::string out = "--nstates " + std::to_string(m.states.size());
    for (std::size_t k = 0; k < m.states.size(); ++k) {
        const sim::State& s = m.states[k];
        const Behaviour& b = s.behaviour;
        const std::string K = std::to_string(k);
        out += " --s" + K + " " + std::to_string(static_cast<int>(b.type));
        switch (b.type) {
        case BehaviourType::Exploration:
            out += " --rwm" + K + " " + std::to_string(b.randomWalkSteps);
            break;
        case BehaviourType::Attraction:
            out += " --att" + K + " " + number(b.attraction);
            break;
        case BehaviourType::Repulsion:
            out += " --rep" + K + " " + number(b.repulsion);
            break;
        case BehaviourType::ColourFollowing:
        case BehaviourType::ColourElusion:
            out += " --vel" + K + " " + number(b.velocity);
            break;
        default:
            break;
        }
        if (b.type != BehaviourType::Phototaxis && b.type != BehaviourType::AntiPhototaxis) {
            out += " --cle" + K + " " + std::to_string(static_cast<int>(b.emitted));
        }
        if (b.readsCamera()) {
            out += " --clr" + K + " " + std::to_string(static_cast<int>(b.colour));
        }
        if (m.states.size() == 1) {
            continue;
        }
        out += " --n" + K + " " + std::to_string(s.transitions.size());
        for (std::size_t j = 0; j < s.transitions.size(); ++j) {
            const sim::Transition& t = s.transitions[j];
            const Condition& c = t.condition;
            const std::string KJ = K + "x" + std::to_string(j);
            out +=
                " --n" + KJ + " " + std::to_string(sim::destinationIndex(static_cast<int>(k), t.destination));
            out += " --c" + KJ + " " + std::to_string(static_cast<int>(c.type));
            if (c.type == ConditionType::NeighbourCount || c.type == ConditionType::InvertedNeighbourCount) {
                out +=
                    " --p" + KJ + " " + std::to_string(c.threshold) + " --w" + KJ + " " + number(c.steepness);
            } else {
                out += " --p" + KJ + " " + number(c.probability);
            }
            if (c.type == ConditionType::ColourDetection) {
                out += " --l" + KJ + " " + std::to_string(static_cast<int>(c.colour));
            }
        }
    }
    return out;
}

} // namespace dtf::core
