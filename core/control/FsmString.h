// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/control/StateMachine.h"

#include <stdexcept>
#include <string>
#include <string_view>

namespace dtf::core {

/// A string that is not a valid AutoMoDe finite-state machine; what() names the token, the state or
/// transition, and what was expected.
class FsmStringError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Reads AutoMoDe's command-line description of a machine (docs/model.md, "FSM strings"), e.g.
/// "--nstates 2 --s0 4 --att0 3.5 --cle0 0 --n0 1 --n0x0 0 --c0x0 2 --p0x0 0.8 --s1 1 ...".
///
/// Accepts what AutoMoDe's builder accepts: flag/value pairs in any order; parameters the machine does
/// not use (an --att for an exploration state, a state beyond --nstates) are ignored, as the builder
/// ignores them. Rejects, with an FsmStringError: a flag without a value, a value without a flag, a
/// flag given twice, an unknown flag, a missing or out-of-range number of states or transitions, an
/// unknown behaviour or condition id, a missing parameter, a value outside its range or of the wrong
/// type, and a destination that is not another state. `--cleK` may be left out (LEDs off), so that
/// Chocolate machines read as they are.
sim::StateMachine parseFsmString(std::string_view text);

/// The canonical string of a valid machine: states in order, each as --sK, its parameters, --nK and its
/// transitions (--nKxJ --cKxJ and their parameters), the grouped order AutoMoDe's builder slices by.
/// Numbers are written in the shortest form that reads back to the same value, so
/// parseFsmString(formatFsmString(m)) == m.
std::string formatFsmString(const sim::StateMachine& machine);

} // namespace dtf::core
