// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/ScenarioFile.h"

#include "core/tuning/TextLines.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace dtf::core {

namespace fs = std::filesystem;

ScenarioFile ScenarioFile::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw ScenarioFileError(path + ": cannot be read");
    }
    const fs::path folder = fs::absolute(fs::path(path)).parent_path();
    const auto resolve = [&](const std::string& p) {
        return p.empty() || fs::path(p).is_absolute() ? p : (folder / p).lexically_normal().string();
    };
    std::map<std::string, std::pair<std::string, int>> options; // name -> (value text, line)
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        const std::string text = trim(withoutComment(line));
        if (text.empty()) {
            continue;
        }
        const auto eq = text.find('=');
        if (eq == std::string::npos) {
            throw ScenarioFileError(path + ":" + std::to_string(number) +
                                    ": expected `name = value`, not \"" + text + "\"");
        }
        options[trim(text.substr(0, eq))] = {trim(text.substr(eq + 1)), number};
    }
    ScenarioFile s;
    const auto where = [&](const std::string& name) {
        return path + ":" + std::to_string(options.at(name).second) + ": " + name;
    };
    const auto string = [&](const std::string& name) {
        std::string v = options.at(name).first;
        if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front()) {
            return v.substr(1, v.size() - 2);
        }
        throw ScenarioFileError(where(name) + " must be a quoted text, not " + v);
    };
    const auto numberOf = [&](const std::string& name) {
        const std::string v = options.at(name).first;
        if (v == "TRUE" || v == "T") {
            return 1.0;
        }
        if (v == "FALSE" || v == "F") {
            return 0.0;
        }
        std::istringstream is(v);
        double d = 0.0;
        if (!(is >> d) || !is.eof()) {
            throw ScenarioFileError(where(name) + " must be a number, not " + v);
        }
        return d;
    };
    const auto integer = [&](const std::string& name, long long lo) {
        const double d = numberOf(name);
        if (d != std::floor(d) || d < static_cast<double>(lo)) {
            throw ScenarioFileError(where(name) + " must be an integer of at least " + std::to_string(lo));
        }
        return static_cast<long long>(d);
    };
    for (const auto& [name, value] : options) {
        if (name == "parameterFile") {
            s.parameterFile = resolve(string(name));
        } else if (name == "targetRunner") {
            s.targetRunner = resolve(string(name));
        } else if (name == "execDir") {
            s.execDir = resolve(string(name));
        } else if (name == "maxExperiments") {
            s.scenario.maxExperiments = integer(name, 1);
        } else if (name == "digits") {
            s.scenario.digits = static_cast<int>(integer(name, 1));
        } else if (name == "seed") {
            s.scenario.seed = static_cast<std::uint64_t>(integer(name, 0));
        } else if (name == "parallel") {
            s.scenario.parallel = static_cast<int>(std::max(1LL, integer(name, 0)));
        } else if (name == "deterministic") {
            s.scenario.deterministic = numberOf(name) != 0.0;
        } else if (name == "sampleInstances") {
            s.scenario.sampleInstances = numberOf(name) != 0.0;
        } else if (name == "firstTest") {
            s.scenario.firstTest = static_cast<int>(integer(name, 1));
        } else if (name == "eachTest") {
            s.scenario.eachTest = static_cast<int>(integer(name, 1));
        } else if (name == "elitist") {
            s.scenario.elitist = numberOf(name) != 0.0;
        } else if (name == "elitistNewInstances") {
            s.scenario.elitistNewInstances = static_cast<int>(integer(name, 0));
        } else if (name == "elitistLimit") {
            s.scenario.elitistLimit = static_cast<int>(integer(name, 0));
        } else if (name == "minNbSurvival") {
            s.scenario.minNbSurvival = static_cast<int>(integer(name, 0));
        } else if (name == "nbIterations") {
            s.scenario.nbIterations = static_cast<int>(integer(name, 0));
        } else if (name == "mu") {
            s.scenario.mu = static_cast<int>(integer(name, 1));
        } else if (name == "confidence") {
            s.scenario.confidence = numberOf(name);
        } else if (name == "softRestart") {
            s.scenario.softRestart = numberOf(name) != 0.0;
        } else if (name != "trainInstancesDir" && name != "trainInstancesFile") {
            s.ignored.push_back(name);
        }
    }
    const auto require = [&](bool ok, const std::string& what) {
        if (!ok) {
            throw ScenarioFileError(path + ": " + what);
        }
    };
    require(!s.parameterFile.empty(), "no parameterFile");
    require(!s.targetRunner.empty(), "no targetRunner");
    require(s.scenario.maxExperiments > 0, "no maxExperiments (the budget)");
    if (s.execDir.empty()) {
        s.execDir = folder.string();
    }
    // Instances: the files of trainInstancesDir, or the lines of trainInstancesFile (prefixed by the folder).
    const std::string dir = options.count("trainInstancesDir") ? string("trainInstancesDir") : "";
    if (options.count("trainInstancesFile")) {
        const std::string file = resolve(string("trainInstancesFile"));
        std::ifstream list(file);
        if (!list) {
            throw ScenarioFileError(where("trainInstancesFile") + ": " + file + " cannot be read");
        }
        while (std::getline(list, line)) {
            const std::string t = trim(withoutComment(line));
            if (!t.empty()) {
                s.instances.push_back(dir.empty() ? t : (fs::path(resolve(dir)) / t).string());
            }
        }
    } else if (!dir.empty()) {
        const std::string d = resolve(dir);
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(d, ec)) {
            if (e.is_regular_file()) {
                s.instances.push_back(e.path().string());
            }
        }
        if (ec) {
            throw ScenarioFileError(where("trainInstancesDir") + ": " + d + " cannot be read");
        }
        std::sort(s.instances.begin(), s.instances.end());
    }
    require(!s.instances.empty(), "no instances (trainInstancesDir or trainInstancesFile)");
    return s;
}

} // namespace dtf::core
