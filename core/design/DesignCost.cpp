// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/DesignCost.h"

#include "base/AtomicFile.h"
#include "base/JsonFile.h"
#include "core/design/DemonstrationDesign.h"
#include "core/mission/MissionFile.h"
#include "core/tuning/ExperimentLog.h"

#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <utility>

namespace dtf::core {

namespace fs = std::filesystem;

DesignCost DesignCost::of(const std::string& folder) {
    const fs::path dir(folder);
    if (!fs::exists(dir / "result.json")) {
        throw RunFolderError(folder + " holds no finished design (no result.json)");
    }
    const fs::path recorded = dir / kFileName;
    if (fs::exists(recorded)) {
        return fromJson(base::loadJson(recorded.string()), recorded.string());
    }
    return count(folder);
}

nlohmann::json DesignCost::json() const {
    return {{"format", "dtf-design-cost"},  {"version", 1},
            {"experiments", experiments},   {"simulations", simulations},
            {"raceSeconds", raceSeconds},   {"estimateSeconds", estimateSeconds},
            {"scoreSeconds", scoreSeconds}, {"leadInSeconds", leadInSeconds}};
}

DesignCost DesignCost::fromJson(const nlohmann::json& j, const std::string& file) {
    try {
        const base::JsonField root(j, file);
        base::checkFormatVersion(root, "dtf-design-cost", 1);
        constexpr long long kMost = std::numeric_limits<long long>::max();
        DesignCost c;
        c.experiments = root["experiments"].integer(0, kMost);
        c.simulations = root["simulations"].integer(0, kMost);
        c.raceSeconds = root["raceSeconds"].number();
        c.estimateSeconds = root["estimateSeconds"].number();
        c.scoreSeconds = root["scoreSeconds"].number();
        c.leadInSeconds = root["leadInSeconds"].number();
        return c;
    } catch (const base::JsonFileError& e) {
        throw RunFolderError(e.what());
    }
}

void DesignCost::record(const std::string& folder) {
    base::AtomicFile::writeAll((fs::path(folder) / kFileName).string(), count(folder).json().dump(2) + "\n");
}

DesignCost DesignCost::count(const std::string& folder) {
    const fs::path dir(folder);
    const std::string settingsPath = (dir / "settings.json").string();
    const DesignSettings settings = DesignSettings::fromJson(base::loadJson(settingsPath), settingsPath);
    const Mission mission = MissionFile::load((dir / "mission.json").string());
    DesignCost c;
    const auto simulate = [&c](long long runs, double seconds, double& part) {
        c.simulations += runs;
        part += static_cast<double>(runs) * seconds;
    };
    simulate(settings.budget.scoreRuns, mission.duration, c.scoreSeconds);
    if (settings.method == DesignMethod::Manual) {
        return c;
    }
    const bool perSubMission = designsPerSubMission(settings.method);
    const int loops = perSubMission ? 2 : 1;
    const int subMissions = static_cast<int>(mission.subMissions.size());
    std::map<int, long long> estimates; // loop -> machines estimated (one per iteration line)
    for (const nlohmann::json& line : DemonstrationDesign::readIterations(folder)) {
        ++estimates[line.value("loop", 1)];
    }
    for (int loop = 1; loop <= loops; ++loop) {
        const double seconds =
            perSubMission ? mission.alone(static_cast<std::size_t>(loop - 1)).duration : mission.duration;
        std::set<std::uint64_t> seeds; // the simulation seeds this loop asks for: one lead-in each
        for (int iteration = 1; iteration <= settings.budget.iterations; ++iteration) {
            const fs::path log =
                dir / "races" /
                ("loop-" + std::to_string(loop) + "-iteration-" + std::to_string(iteration) + ".jsonl");
            if (!fs::exists(log)) {
                continue; // learning stopped before its last iteration
            }
            const std::vector<Experiment> experiments = ExperimentLog::read(log.string());
            c.experiments += static_cast<long long>(experiments.size());
            if (settings.objective() == RaceDesigner::Objective::ByRank) {
                // Instances k i .. k i + k - 1 are the sub-missions of one simulation (RaceDesigner).
                std::set<std::pair<int, int>> twins;
                for (const Experiment& e : experiments) {
                    twins.emplace(e.configuration, e.instance / subMissions);
                }
                simulate(static_cast<long long>(twins.size()), seconds, c.raceSeconds);
            } else {
                simulate(static_cast<long long>(experiments.size()), seconds, c.raceSeconds);
                for (const Experiment& e : experiments) {
                    seeds.insert(e.seed);
                }
            }
        }
        const long long estimateRuns = estimates[loop] * settings.budget.estimationRuns;
        simulate(estimateRuns, seconds, c.estimateSeconds);
        if (settings.method == DesignMethod::TwoSoSeq && loop > 1) {
            // The estimates draw their seeds from a stream of their own: the same runs in every iteration.
            const double leadIn = mission.alone(static_cast<std::size_t>(loop - 2)).duration;
            simulate(static_cast<long long>(seeds.size()) + settings.budget.estimationRuns, leadIn,
                     c.leadInSeconds);
        }
    }
    return c;
}

} // namespace dtf::core
