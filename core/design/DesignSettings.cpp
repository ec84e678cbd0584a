// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/DesignSettings.h"

#include "core/design/RaceDesigner.h"

namespace dtf::core {

nlohmann::json DesignSettings::json() const {
    nlohmann::json j = {{"format", "dtf-design-settings"},
                        {"version", kVersion},
                        {"mission", missionPath},
                        {"method", std::string(methodKey(method))},
                        {"seed", seed},
                        {"baselineFolder", baselineFolder}};
    budget.writeTo(j);
    if (warmStart) { // written only when on, so that the settings of every other design read as before
        j["warmStart"] = true;
    }
    return j;
}

DesignSettings DesignSettings::fromJson(const nlohmann::json& j, const std::string& source) {
    try {
        const base::JsonField root(j, source);
        base::checkFormatVersion(root, "dtf-design-settings", kVersion);
        DesignSettings s;
        s.missionPath = root["mission"].string();
        const std::string method = root["method"].string();
        const auto m = methodFromKey(method);
        if (!m) {
            root["method"].fail("unknown method \"" + method + "\"");
        }
        s.method = *m;
        s.budget = DesignBudget::readFrom(root);
        s.seed = root["seed"].unsignedInteger();
        s.baselineFolder = root.optionalString("baselineFolder");
        if (const auto w = root.optional("warmStart")) {
            s.warmStart = w->boolean();
        }
        return s;
    } catch (const base::JsonFileError& e) {
        throw DesignSettingsError(e.what());
    }
}

RaceDesigner::Objective DesignSettings::objective() const {
    return method == DesignMethod::MoRank ? RaceDesigner::Objective::ByRank
                                          : RaceDesigner::Objective::WeightedSum;
}

Scenario DesignSettings::raceScenario() const {
    Scenario scenario = RaceDesigner::scenarioFor(objective());
    scenario.maxExperiments = budget.experimentsPerRace;
    scenario.nbIterations = budget.raceIterations;
    return scenario;
}

long long DesignSettings::minimumBudget() const {
    return RaceBudget(raceScenario(), RaceDesigner::space().freeCount()).minimum();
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
    if (budget.iterations < 1) {
        throw DesignSettingsError("--iterations must be at least 1 (got " +
                                  std::to_string(budget.iterations) + ")");
    }
    if (budget.estimationRuns < 1 || budget.scoreRuns < 1) {
        throw DesignSettingsError("--estimation-runs and --score-runs must be at least 1");
    }
    if (warmStart && method == DesignMethod::Manual) {
        throw DesignSettingsError("--warm-start needs a method that races; the manual baseline does not");
    }
    if (budget.raceIterations < 0) {
        throw DesignSettingsError("--race-iterations must not be negative");
    }
    if (method != DesignMethod::Manual) {
        if (const long long least = minimumBudget(); budget.experimentsPerRace < least) {
            throw DesignSettingsError(
                "--budget " + std::to_string(budget.experimentsPerRace) +
                " is below one race: Iterated F-race on the TuttiFrutti space needs at "
                "least " +
                std::to_string(least) + " experiments" +
                (budget.raceIterations == 0 ? " (fewer with --race-iterations 2)" : ""));
        }
    }
}

} // namespace dtf::core
