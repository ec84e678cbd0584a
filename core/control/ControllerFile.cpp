// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/control/ControllerFile.h"

#include "core/control/FsmString.h"
#include "sim/control/StateMachineController.h"
#include "sim/control/SwitchedController.h"
#include "sim/io/AtomicFile.h"
#include "sim/io/ReadFile.h"

#include <fstream>
#include <sstream>

namespace dtf::core {

namespace {
constexpr const char* kFormat = "dtf-controller";

[[noreturn]] void fail(const std::string& source, const std::string& field, const std::string& problem) {
    throw ControllerFileError(source + ": " + (field.empty() ? "" : "field \"" + field + "\": ") + problem);
}

std::string stringField(const nlohmann::json& j, const std::string& source, const std::string& field,
                        bool required) {
    if (!j.contains(field)) {
        if (required) {
            fail(source, field, "missing");
        }
        return "";
    }
    if (!j[field].is_string()) {
        fail(source, field, "must be a string");
    }
    return j[field].get<std::string>();
}

sim::StateMachine machineField(const nlohmann::json& j, const std::string& source, const std::string& field) {
    try {
        return parseFsmString(stringField(j, source, field, true));
    } catch (const FsmStringError& e) {
        fail(source, field, e.what());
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
    if (!j.is_object()) {
        fail(source, "", "not a controller file (expected a JSON object)");
    }
    if (stringField(j, source, "format", true) != kFormat) {
        fail(source, "format", "must be \"dtf-controller\"");
    }
    if (!j.contains("version") || !j["version"].is_number_integer()) {
        fail(source, "version", "missing or not an integer");
    }
    if (const int v = j["version"].get<int>(); v < 1 || v > kVersion) {
        fail(source, "version", std::to_string(v) + " is not supported (this program reads version 1)");
    }
    ControllerDescription d;
    d.modules = stringField(j, source, "modules", false);
    if (d.modules.empty()) {
        d.modules = "tuttifrutti";
    } else if (d.modules != "tuttifrutti" && d.modules != "chocolate") {
        fail(source, "modules", "must be \"tuttifrutti\" or \"chocolate\", not \"" + d.modules + "\"");
    }
    d.note = stringField(j, source, "note", false);
    const std::string kind = stringField(j, source, "kind", true);
    if (kind == "state-machine") {
        d.first = machineField(j, source, "fsm");
    } else if (kind == "switched") {
        d.first = machineField(j, source, "first");
        d.second = machineField(j, source, "second");
        if (const std::string s = stringField(j, source, "switch", false); !s.empty() && s != "blue-block") {
            fail(source, "switch", "only \"blue-block\" is known, not \"" + s + "\"");
        }
    } else {
        fail(source, "kind", "must be \"state-machine\" or \"switched\", not \"" + kind + "\"");
    }
    return d;
}

ControllerDescription ControllerDescription::load(const std::string& path) {
    const std::optional<std::string> text = sim::readFile(path);
    if (!text) {
        throw ControllerFileError(path + ": cannot be read");
    }
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(*text);
    } catch (const nlohmann::json::exception& e) { // a syntax error, or a number too large for a double
        throw ControllerFileError(path + ": not valid JSON (" + e.what() + ")");
    }
    return fromJson(j, path);
}

void ControllerDescription::save(const std::string& path) const {
    sim::AtomicFile::writeAll(path, json().dump(2) + "\n");
}

} // namespace dtf::core
