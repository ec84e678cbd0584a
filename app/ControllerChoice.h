// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"
#include "core/mission/Mission.h"

#include <string>

namespace dtf::app {

/// The controller a command runs, as the user named it: --fsm "<string>", --controller FILE or
/// --baseline (the hand-made machines of missions/baseline/ next to the mission file, joined by the
/// switch for a composite mission). Throws std::invalid_argument with a one-line message naming the
/// option and the problem.
struct ControllerChoice {
    std::string fsm;
    std::string controllerFile;
    bool baseline = false;

    bool given() const { return !fsm.empty() || !controllerFile.empty() || baseline; }
    /// What runs, in words ("the FSM --nstates 1 ...", "controller file c.json", "the manual baseline").
    std::string describe() const;
    /// The machine or switched pair named, checked. missionPath is needed for --baseline only.
    core::ControllerDescription description(const core::Mission* mission,
                                            const std::string& missionPath) const;
};

} // namespace dtf::app
