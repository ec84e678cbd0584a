// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/ManualBaseline.h"

#include <filesystem>

namespace dtf::core {

std::string bundledBaselineFolder() {
    return DTF_BUNDLED_BASELINE;
}

std::string baselineFolderFor(const Mission& mission, const std::string& missionPath) {
    std::vector<std::string> places;
    if (!missionPath.empty()) {
        places.push_back((std::filesystem::path(missionPath).parent_path() / "baseline").string());
    }
    places.push_back(bundledBaselineFolder());
    std::string missing, labels;
    int without = 0;
    for (const std::string& folder : places) {
        missing.clear();
        labels.clear();
        without = 0;
        for (const SubMission& s : mission.subMissions) {
            const std::filesystem::path file = std::filesystem::path(folder) / (s.label + ".json");
            if (!std::filesystem::exists(file)) {
                missing += (missing.empty() ? "" : ", ") + file.string();
                labels += (labels.empty() ? "" : ", ") + s.label;
                ++without;
            }
        }
        if (missing.empty()) {
            return folder;
        }
    }
    std::string looked;
    for (const std::string& p : places) {
        looked += (looked.empty() ? "" : " nor in ") + p + "/";
    }
    throw ControllerFileError("mission " + mission.name + ": no manual baseline for sub-mission" +
                              (without == 1 ? " " : "s ") + labels + ", neither in " + looked +
                              " (missing there: " + missing + "); give one with --baseline-folder");
}

std::string manualBaselineProblem(const Mission& mission, const std::string& missionPath) {
    try {
        baselineFolderFor(mission, missionPath);
        return {};
    } catch (const ControllerFileError& e) {
        return std::string("--method manual: ") + e.what();
    }
}

ControllerDescription manualBaseline(const Mission& mission, const std::string& folder) {
    if (mission.subMissions.empty() || mission.subMissions.size() > 2) {
        throw ControllerFileError("the manual baseline joins one or two sub-missions; mission " +
                                  mission.name + " has " + std::to_string(mission.subMissions.size()));
    }
    std::vector<sim::StateMachine> machines;
    for (const SubMission& s : mission.subMissions) {
        machines.push_back(
            ControllerDescription::load((std::filesystem::path(folder) / (s.label + ".json")).string())
                .first);
    }
    ControllerDescription d;
    d.first = machines[0];
    if (machines.size() == 2) {
        d.second = machines[1];
    }
    d.modules = "chocolate";
    d.note = "manual baseline of mission " + mission.name + " (" + folder + ")";
    return d;
}

} // namespace dtf::core
