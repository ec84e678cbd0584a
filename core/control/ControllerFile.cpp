// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/control/ControllerFile.h"

#include "base/AtomicFile.h"
#include "base/JsonFile.h"
#include "core/control/FsmString.h"
#include "sim/control/StateMachineController.h"
#include "sim/control/SwitchedController.h"

#include <fstream>
#include <sstream>

namespace dtf::core {

namespace {
constexpr const char* kFormat = "dtf-controller";

sim::StateMachine machineOf(const base::JsonField& f) {
    try {
        return parseFsmString(f.string());
    } catch (const FsmStringError& e) {
        f.fail(e.what());
    }
}
} // namespace

sim::ControllerFactory ControllerDescription::factory() const {
    return second ? sim::SwitchedController::factory(first, *second)
                  : sim::StateMachineController::factory(first);
}

nlohmann::json ControllerDescription::json() const {
    nlohmann::json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["kind"] = switched() ? "switched" : "state-machine";
    j["modules"] = modules;
    if (switched()) {
        j["first"] = formatFsmString(first);
        j["second"] = formatFsmString(*second);
        j["switch"] = "blue-block";
    } else {
        j["fsm"] = formatFsmString(first);
    }
    if (!note.empty()) {
        j["note"] = note;
    }
    return j;
}

ControllerDescription ControllerDescription::fromJson(const nlohmann::json& j, const std::string& source) {
    try {
        const base::JsonField root(j, source);
        base::checkFormatVersion(root, kFormat, kVersion);
        ControllerDescription d;
        d.modules = root.optionalString("modules");
        if (d.modules.empty()) {
            d.modules = "tuttifrutti";
        } else if (d.modules != "tuttifrutti" && d.modules != "chocolate") {
            root["modules"].fail("must be \"tuttifrutti\" or \"chocolate\", not \"" + d.modules + "\"");
        }
        d.note = root.optionalString("note");
        const std::string kind = root["kind"].string();
        if (kind == "state-machine") {
            d.first = machineOf(root["fsm"]);
        } else if (kind == "switched") {
            d.first = machineOf(root["first"]);
            d.second = machineOf(root["second"]);
            if (const std::string s = root.optionalString("switch"); !s.empty() && s != "blue-block") {
                root["switch"].fail("only \"blue-block\" is known, not \"" + s + "\"");
            }
        } else {
            root["kind"].fail("must be \"state-machine\" or \"switched\", not \"" + kind + "\"");
        }
        return d;
    } catch (const base::JsonFileError& e) {
        throw ControllerFileError(e.what());
    }
}

ControllerDescription ControllerDescription::load(const std::string& path) {
    nlohmann::json j;
    try {
        j = base::loadJson(path); // also a syntax error, or a number too large for a double
    } catch (const base::JsonFileError& e) {
        throw ControllerFileError(e.what());
    }
    return fromJson(j, path);
}

void ControllerDescription::save(const std::string& path) const {
    base::AtomicFile::writeAll(path, json().dump(2) + "\n");
}

} // namespace dtf::core
