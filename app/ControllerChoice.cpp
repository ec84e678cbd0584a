// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/ControllerChoice.h"

#include "core/control/ControllerFile.h"
#include "core/control/FsmString.h"
#include "sim/control/StateMachineController.h"
#include "sim/control/SwitchedController.h"

#include <filesystem>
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
    // missions/AB.json -> missions/baseline/A.json and B.json.
    const std::filesystem::path folder = std::filesystem::path(missionPath).parent_path() / "baseline";
    std::vector<sim::StateMachine> machines;
    for (const core::SubMission& s : mission->subMissions) {
        const std::string file = (folder / (s.label + ".json")).string();
        try {
            machines.push_back(core::ControllerDescription::load(file).first);
        } catch (const core::ControllerFileError& e) {
            throw std::invalid_argument(std::string("--baseline: ") + e.what());
        }
    }
    if (machines.size() == 1) {
        return sim::StateMachineController::factory(machines[0]);
    }
    if (machines.size() == 2) {
        return sim::SwitchedController::factory(machines[0], machines[1]);
    }
    throw std::invalid_argument("--baseline: the switch joins two sub-missions; this mission has " +
                                std::to_string(machines.size()));
}

} // namespace dtf::app
