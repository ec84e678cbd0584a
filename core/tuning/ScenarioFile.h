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

/// An irace 3.5 scenario file (R assignments, `name = value`, `#` comments). Each option irace 3.5 knows is
/// read as its row of scenarioOptions() says: honoured, accepted without effect, or, when set to a value dtf
/// does not do, listed in `unsupported` with the row's reason; an option irace does not know, or a value of
/// the wrong kind, is an error that names the file, the line and the option. Relative paths are taken from
/// the scenario file's folder.
struct ScenarioFile {
    /// An option set to something dtf does not do.
    struct Unsupported {
        std::string option;
        std::string value; ///< as written
        int line = 0;
        std::string why;
    };

    Scenario scenario;
    std::string path; ///< the scenario file
    std::string parameterFile;
    std::string targetRunner;
    std::string execDir;
    std::vector<std::string> instances;     ///< as passed to the target runner
    std::string forbiddenFile;              ///< empty: none
    std::string configurationsFile;         ///< empty: none
    std::vector<std::string> testInstances; ///< empty: no testing phase
    int testNbElites = 1;
    bool testIterationElites = false;
    int targetRunnerRetries = 0;
    bool quiet = false;
    std::vector<Unsupported> unsupported;

    static ScenarioFile load(const std::string& path);

    /// One line for an unsupported option: "scenario.txt:7: maxTime = 3600: dtf does not support it (...)".
    std::string describe(const Unsupported& u) const;
};

} // namespace dtf::core
