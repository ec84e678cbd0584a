// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/DesignSettings.h"

#include "core/design/RaceDesigner.h"

namespace dtf::core::design {

nlohmann::json DesignSettings::json() const {
    return {{"format", "dtf-design-settings"},  {"version", kVersion},
            {"mission", missionPath},           {"method", std::string(methodKey(method))},
            {"iterations", iterations},         {"budget", budget},
            {"raceIterations", raceIterations}, {"seed", seed},
            {"estimationRuns", estimationRuns}, {"scoreRuns", scoreRuns},
            {"baselineFolder", baselineFolder}};
}

DesignSettings DesignSettings::fromJson(const nlohmann::json& j, const std::string& source) {
    const auto fail = [&](const std::string& field, const std::string& problem) {
        return DesignSettingsError(source + ": " + field + ": " + problem);
    };
    if (!j.is_object() || j.value("format", "") != "dtf-design-settings") {
        throw fail("format", "not a dtf-design-settings file");
    }
    if (j.value("version", 0) != kVersion) {
        throw fail("version", "this program reads version " + std::to_string(kVersion));
    }
    DesignSettings s;
    try {
        s.missionPath = j.at("mission").get<std::string>();
        const auto method = methodFromKey(j.at("method").get<std::string>());
        if (!method) {
            throw fail("method", "unknown method \"" + j.at("method").get<std::string>() + "\"");
        }
        s.method = *method;
        s.iterations = j.at("iterations").get<int>();
        s.budget = j.at("budget").get<long long>();
        s.raceIterations = j.at("raceIterations").get<int>();
        s.seed = j.at("seed").get<std::uint64_t>();
        s.estimationRuns = j.at("estimationRuns").get<int>();
        s.scoreRuns = j.at("scoreRuns").get<int>();
        s.baselineFolder = j.value("baselineFolder", "");
    } catch (const nlohmann::json::exception& e) {
        throw DesignSettingsError(source + ": " + e.what());
    }
    return s;
}

RaceDesigner::Objective DesignSettings::objective() const {
    return method == DesignMethod::MoRank ? RaceDesigner::Objective::ByRank
                                          : RaceDesigner::Objective::WeightedSum;
}

tuning::Scenario DesignSettings::raceScenario() const {
    tuning::Scenario scenario = RaceDesigner::scenarioFor(objective());
    scenario.maxExperiments = budget;
    scenario.nbIterations = raceIterations;
    return scenario;
}

long long DesignSettings::minimumBudget() const {
    return tuning::IteratedRace(RaceDesigner::space(), raceScenario(), 1).minimumBudget();
}

void DesignSettings::check(const Mission& mission) const {
    if (method != DesignMethod::Manual && mission.subMissions.size() != 2) {
        throw DesignSettingsError("--method " + std::string(methodKey(method)) +
                                  " designs for a composite mission of two sub-missions; mission " +
                                  mission.name + " has " + std::to_string(mission.subMissions.size()));
    }
    if (method == DesignMethod::Manual && mission.subMissions.size() > 2) {
        throw DesignSettingsError("--method manual joins at most two sub-missions; mission " + mission.name +
                                  " has " + std::to_string(mission.subMissions.size()));
    }
    if (iterations < 1) {
        throw DesignSettingsError("--iterations must be at least 1 (got " + std::to_string(iterations) + ")");
    }
    if (estimationRuns < 1 || scoreRuns < 1) {
        throw DesignSettingsError("--estimation-runs and --score-runs must be at least 1");
    }
    if (raceIterations < 0) {
        throw DesignSettingsError("--race-iterations must not be negative");
    }
    if (method != DesignMethod::Manual) {
        if (const long long least = minimumBudget(); budget < least) {
            throw DesignSettingsError("--budget " + std::to_string(budget) +
                                      " is below one race: Iterated F-race on the TuttiFrutti space needs at "
                                      "least " +
                                      std::to_string(least) + " experiments" +
                                      (raceIterations == 0 ? " (fewer with --race-iterations 2)" : ""));
        }
    }
}

} // namespace dtf::core::design
