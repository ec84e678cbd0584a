// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/IteratedRace.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace dtf::core {

class ScenarioFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// An irace scenario file (R assignments, `name = value`, `#` comments) with the options that matter:
/// parameterFile, targetRunner, execDir, trainInstancesDir / trainInstancesFile, maxExperiments,
/// digits, seed, parallel, deterministic, sampleInstances, firstTest, eachTest, elitist,
/// elitistNewInstances, elitistLimit, minNbSurvival, nbIterations, mu, confidence, softRestart.
/// Other options are accepted and ignored (listed in `ignored`). Relative paths are taken from the
/// scenario file's folder.
struct ScenarioFile {
    Scenario scenario;
    std::string parameterFile;
    std::string targetRunner;
    std::string execDir;
    std::vector<std::string> instances; ///< as passed to the target runner
    std::vector<std::string> ignored;   ///< options read but not used

    static ScenarioFile load(const std::string& path);
};

} // namespace dtf::core
