// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/ControllerChoice.h"

#include "core/control/FsmString.h"
#include "core/design/ManualBaseline.h"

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

core::ControllerDescription ControllerChoice::description(const core::Mission* mission,
                                                          const std::string& missionPath) const {
    core::ControllerDescription d;
    if (!fsm.empty()) {
        try {
            d.first = core::parseFsmString(fsm);
        } catch (const core::FsmStringError& e) {
            throw std::invalid_argument(std::string("--fsm: ") + e.what());
        }
    } else if (!controllerFile.empty()) {
        try {
            d = core::ControllerDescription::load(controllerFile);
        } catch (const core::ControllerFileError& e) {
            throw std::invalid_argument(std::string("--controller ") + e.what());
        }
    } else if (!baseline || mission == nullptr) {
        throw std::invalid_argument("no controller given: use --fsm, --controller or --baseline");
    } else {
        // missions/AB.json -> missions/baseline/A.json and B.json (else the bundled ones), joined by the
        // switch.
        try {
            d = core::manualBaseline(*mission, core::baselineFolderFor(*mission, missionPath));
        } catch (const core::ControllerFileError& e) {
            throw std::invalid_argument(std::string("--baseline: ") + e.what());
        }
    }
    (void)d.factory(); // a machine that cannot run is refused here, before any simulation
    return d;
}

} // namespace dtf::app
