// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/control/StateMachine.h"

#include <string>

namespace dtf::core {

/// The machine in words, one line per state and per transition, for `dtf fsm explain`:
///
///     State 0 (initial): attraction with alpha 3.5; LEDs off.
///       -> state 1 on a white floor, with probability 0.8 per step.
std::string explainStateMachine(const sim::StateMachine& machine);

} // namespace dtf::core
