// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DesignBudget.h"
#include "core/design/DesignMethod.h"
#include "core/design/RaceDesigner.h"
#include "core/mission/Mission.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace dtf::core {

/// A design's settings that cannot be used; what() names the setting and the problem.
class DesignSettingsError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// Everything that decides a design's result (the number of threads does not: the same settings give
/// the same design on any number of threads or processes).
struct DesignSettings {
    /// 2: the run folder's settings.json also records the simulator model (RunFolder), so that a program
    /// from before models, which would resume a run on whatever simulator it has, refuses the file.
    static constexpr int kVersion = 2;

    std::string missionPath; ///< as given; the run directory keeps its own copy of the mission
    DesignMethod method = DesignMethod::Mo;
    DesignBudget budget;
    std::uint64_t seed = 1;
    std::string baselineFolder; ///< manual: the folder of the hand-made machines (default: baseline/ beside
                                ///< the mission)
    /// Each apprenticeship iteration's race starts from the elites of the iteration before it (the first
    /// race of each loop from nothing): docs/model.md, "Warm start".
    bool warmStart = false;

    nlohmann::json json() const;
    /// `source` names the file in messages. Reads this version and older ones (base/JsonFile.h).
    static DesignSettings fromJson(const nlohmann::json& j, const std::string& source);

    /// Throws DesignSettingsError naming the problem when these settings cannot design for `mission`: a
    /// composite method on a mission that does not have two sub-missions, a budget below one race, ...
    void check(const Mission& mission) const;
    /// The smallest budget one race of this method accepts.
    long long minimumBudget() const;
    /// How this method's races compare candidates.
    RaceDesigner::Objective objective() const;
    /// The scenario of this method's races: its objective's settings, the budget and race iterations (the
    /// seed is each race's own).
    Scenario raceScenario() const;
};

} // namespace dtf::core
