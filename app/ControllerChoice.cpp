// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/ControllerChoice.h"

#include "core/control/ControllerFile.h"
#include "core/control/FsmString.h"
#include "core/design/ManualBaseline.h"
#include "sim/control/StateMachineController.h"

#include <stdexcept>

namespace dtf::app {

std::string ControllerChoice::describe() const {
    if (!fsm.empty()) {
        return "the FSM " + fsm;
    }
    if (!controllerFile.empty()) {
        return "controller file " + controllerFile;
    }
    return baseline ? "the manual baseline" : "the random-walk test controller";
}

sim::ControllerFactory ControllerChoice::factory(const core::Mission* mission,
                                                 const std::string& missionPath) const {
    if (!fsm.empty()) {
        try {
            return sim::StateMachineController::factory(core::parseFsmString(fsm));
        } catch (const core::FsmStringError& e) {
            throw std::invalid_argument(std::string("--fsm: ") + e.what());
        }
    }
    if (!controllerFile.empty()) {
        try {
            return core::ControllerDescription::load(controllerFile).factory();
        } catch (const core::ControllerFileError& e) {
            throw std::invalid_argument(std::string("--controller ") + e.what());
        }
    }
    if (!baseline || mission == nullptr) {
        throw std::invalid_argument("no controller given: use --fsm, --controller or --baseline");
    }
    // missions/AB.json -> missions/baseline/A.json and B.json (else the bundled ones), joined by the switch.
    try {
        return core::manualBaseline(*mission, core::baselineFolderFor(*mission, missionPath)).factory();
    } catch (const core::ControllerFileError& e) {
        throw std::invalid_argument(std::string("--baseline: ") + e.what());
    }
}

} // namespace dtf::app
