// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/ScenarioFile.h"

#include "core/tuning/ScenarioOptions.h"
#include "core/tuning/TextLines.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace dtf::core {

namespace fs = std::filesystem;

namespace {

/// A value as an R assignment writes it.
struct RValue {
    enum class Kind { Text, Number, Logical, Na, Null };
    Kind kind = Kind::Na;
    std::string text;    ///< Text
    double number = 0.0; ///< Number; Logical as 0 / 1
};

std::optional<RValue> parseValue(const std::string& v) {
    if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front()) {
        return RValue{RValue::Kind::Text, v.substr(1, v.size() - 2), 0.0};
    }
    if (v == "TRUE" || v == "T") {
        return RValue{RValue::Kind::Logical, "", 1.0};
    }
    if (v == "FALSE" || v == "F") {
        return RValue{RValue::Kind::Logical, "", 0.0};
    }
    if (v == "NA") {
        return RValue{RValue::Kind::Na, "", 0.0};
    }
    if (v == "NULL") {
        return RValue{RValue::Kind::Null, "", 0.0};
    }
    std::istringstream is(v);
    double d = 0.0;
    if ((is >> d) && is.eof()) {
        return RValue{RValue::Kind::Number, "", d};
    }
    return std::nullopt;
}

/// Whether `v` is irace's default `d` (its defaults are texts: "1" for TRUE, "" or "NA" for none).
bool isDefault(const RValue& v, const std::string& d) {
    const bool none = d.empty() || d == "NA";
    switch (v.kind) {
    case RValue::Kind::Na:
    case RValue::Kind::Null:
        return none;
    case RValue::Kind::Text:
        return v.text == d || (none && v.text.empty());
    case RValue::Kind::Number:
    case RValue::Kind::Logical: {
        const std::optional<RValue> n = parseValue(d);
        return n && n->kind == RValue::Kind::Number && n->number == v.number;
    }
    }
    return false;
}

struct Option {
    std::string text; ///< the value as written
    RValue value;
    int line = 0;
};

} // namespace

std::string ScenarioFile::describe(const Unsupported& u) const {
    return path + ":" + std::to_string(u.line) + ": " + u.option + " = " + u.value +
           ": dtf does not support it (" + u.why + ")";
}

ScenarioFile ScenarioFile::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw ScenarioFileError(path + ": cannot be read");
    }
    const fs::path folder = fs::absolute(fs::path(path)).parent_path();
    const auto resolve = [&](const std::string& p) {
        return p.empty() || fs::path(p).is_absolute() ? p : (folder / p).lexically_normal().string();
    };
    std::map<std::string, Option> options;
    ScenarioFile s;
    s.path = path;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        const std::string text = trim(withoutComment(line));
        if (text.empty()) {
            continue;
        }
        const std::string at = path + ":" + std::to_string(number) + ": ";
        const auto eq = text.find('=');
        if (eq == std::string::npos) {
            throw ScenarioFileError(at + "expected `name = value`, not \"" + text + "\"");
        }
        const std::string name = trim(text.substr(0, eq));
        const std::string written = trim(text.substr(eq + 1));
        const ScenarioOption* option = findScenarioOption(name);
        if (option == nullptr && name.starts_with(".")) {
            continue; // irace's user variables (names that start with a dot): for R code, not for irace
        }
        if (option == nullptr) {
            const std::string closest(closestScenarioOption(name));
            throw ScenarioFileError(at + "unknown option \"" + name + "\": irace 3.5 has no such option" +
                                    (closest.empty() ? "" : " (did you mean " + closest + "?)"));
        }
        const std::optional<RValue> value = parseValue(written);
        if (!value) {
            throw ScenarioFileError(at + name + " = " + written +
                                    ": a value is a quoted text, a number, TRUE, FALSE, NA or NULL");
        }
        options[name] = {written, *value, number};
        if (option->status == OptionStatus::Refused &&
            !isDefault(*value, std::string(option->iraceDefault))) {
            s.unsupported.push_back({name, written, number, std::string(option->reason)});
        }
    }
    const auto where = [&](const std::string& name) {
        return path + ":" + std::to_string(options.at(name).line) + ": " + name;
    };
    const auto has = [&](const std::string& name) {
        const auto it = options.find(name);
        return it != options.end() && it->second.value.kind != RValue::Kind::Na &&
               it->second.value.kind != RValue::Kind::Null &&
               !(it->second.value.kind == RValue::Kind::Text && it->second.value.text.empty());
    };
    const auto string = [&](const std::string& name) {
        const Option& o = options.at(name);
        if (o.value.kind != RValue::Kind::Text) {
            throw ScenarioFileError(where(name) + " must be a quoted text, not " + o.text);
        }
        return o.value.text;
    };
    const auto numberOf = [&](const std::string& name) {
        const Option& o = options.at(name);
        if (o.value.kind == RValue::Kind::Number || o.value.kind == RValue::Kind::Logical) {
            return o.value.number;
        }
        if (o.value.kind == RValue::Kind::Text) { // irace reads "5" as 5
            if (const std::optional<RValue> n = parseValue(o.value.text);
                n && n->kind == RValue::Kind::Number) {
                return n->number;
            }
        }
        throw ScenarioFileError(where(name) + " must be a number, not " + o.text);
    };
    const auto integer = [&](const std::string& name, long long lo) {
        const double d = numberOf(name);
        if (d != std::floor(d) || d < static_cast<double>(lo)) {
            throw ScenarioFileError(where(name) + " must be an integer of at least " + std::to_string(lo) +
                                    ", not " + options.at(name).text);
        }
        return static_cast<long long>(d);
    };
    const auto boolean = [&](const std::string& name) {
        const double d = numberOf(name);
        if (d != 0.0 && d != 1.0) {
            throw ScenarioFileError(where(name) + " must be TRUE or FALSE (1 or 0), not " +
                                    options.at(name).text);
        }
        return d != 0.0;
    };
    for (const auto& [name, o] : options) {
        if (!has(name)) {
            continue; // NA, NULL or "": irace's default
        }
        if (name == "parameterFile") {
            s.parameterFile = resolve(string(name));
        } else if (name == "targetRunner") {
            s.targetRunner = resolve(string(name));
        } else if (name == "execDir") {
            s.execDir = resolve(string(name));
        } else if (name == "forbiddenFile") {
            s.forbiddenFile = resolve(string(name));
        } else if (name == "configurationsFile") {
            s.configurationsFile = resolve(string(name));
        } else if (name == "maxExperiments") {
            s.scenario.maxExperiments = integer(name, 1);
        } else if (name == "digits") {
            s.scenario.digits = static_cast<int>(integer(name, 1));
            if (s.scenario.digits > 15) {
                throw ScenarioFileError(where(name) + " must be at most 15, as in irace");
            }
        } else if (name == "seed") {
            s.scenario.seed = static_cast<std::uint64_t>(integer(name, 0));
        } else if (name == "parallel") {
            s.scenario.parallel = static_cast<int>(std::max(1LL, integer(name, 0)));
        } else if (name == "deterministic") {
            s.scenario.deterministic = boolean(name);
        } else if (name == "sampleInstances") {
            s.scenario.sampleInstances = boolean(name);
        } else if (name == "firstTest") {
            s.scenario.firstTest = static_cast<int>(integer(name, 1));
        } else if (name == "eachTest") {
            s.scenario.eachTest = static_cast<int>(integer(name, 1));
        } else if (name == "elitist") {
            s.scenario.elitist = boolean(name);
        } else if (name == "elitistNewInstances") {
            s.scenario.elitistNewInstances = static_cast<int>(integer(name, 0));
        } else if (name == "elitistLimit") {
            s.scenario.elitistLimit = static_cast<int>(integer(name, 0));
        } else if (name == "minNbSurvival") {
            s.scenario.minNbSurvival = static_cast<int>(integer(name, 0));
        } else if (name == "nbIterations") {
            s.scenario.nbIterations = static_cast<int>(integer(name, 0));
        } else if (name == "nbExperimentsPerIteration") {
            s.scenario.nbExperimentsPerIteration = integer(name, 0);
        } else if (name == "nbConfigurations") {
            s.scenario.nbConfigurations = static_cast<int>(integer(name, 0));
        } else if (name == "mu") {
            s.scenario.mu = static_cast<int>(integer(name, 1));
        } else if (name == "confidence") {
            s.scenario.confidence = numberOf(name);
            if (!(s.scenario.confidence > 0.0 && s.scenario.confidence < 1.0)) {
                throw ScenarioFileError(where(name) + " must be between 0 and 1, not " + o.text);
            }
        } else if (name == "softRestart") {
            s.scenario.softRestart = boolean(name);
        } else if (name == "softRestartThreshold") {
            s.scenario.softRestartThreshold = numberOf(name);
            if (!(s.scenario.softRestartThreshold >= 0.0 && s.scenario.softRestartThreshold <= 1.0)) {
                throw ScenarioFileError(where(name) + " must be between 0 and 1, not " + o.text);
            }
        } else if (name == "testNbElites") {
            s.testNbElites = static_cast<int>(integer(name, 0));
        } else if (name == "testIterationElites") {
            s.testIterationElites = boolean(name);
        } else if (name == "targetRunnerRetries") {
            s.targetRunnerRetries = static_cast<int>(integer(name, 0));
        } else if (name == "quiet") {
            s.quiet = boolean(name);
        } else if (name == "testType") {
            std::string t = string(name);
            std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
            if (t == "t-test" || t == "t-test-bonferroni" || t == "t-test-holm") {
                s.unsupported.push_back(
                    {name, o.text, o.line, std::string(findScenarioOption(name)->reason)});
            } else if (t != "f-test" && t != "friedman") { // irace's names of the Friedman test
                throw ScenarioFileError(where(name) +
                                        " must be F-test (or friedman), t-test, t-test-bonferroni "
                                        "or t-test-holm, not " +
                                        o.text);
            }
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
    // Instances as irace reads them: the lines of the file (without comments, prefixed by the folder when
    // there is one), or else every file under the folder that is not hidden, in sorted order. The training
    // folder is irace's default, ./Instances, when the scenario does not set it (to "" for none).
    const auto readInstances = [&](const std::string& dirOption, const std::string& fileOption,
                                   const std::string& defaultDir) {
        std::vector<std::string> out;
        const std::string dir = has(dirOption)             ? resolve(string(dirOption))
                                : options.count(dirOption) ? std::string()
                                                           : resolve(defaultDir);
        const std::string dirWhere = options.count(dirOption)
                                         ? where(dirOption)
                                         : path + ": " + dirOption + " (irace's default, " + defaultDir + ")";
        if (has(fileOption)) {
            const std::string file = resolve(string(fileOption));
            std::ifstream list(file);
            if (!list) {
                throw ScenarioFileError(where(fileOption) + ": " + file + " cannot be read");
            }
            while (std::getline(list, line)) {
                const std::string t = trim(withoutComment(line));
                if (!t.empty()) {
                    out.push_back(dir.empty() ? t : (fs::path(dir) / t).string());
                }
            }
            if (out.empty()) {
                throw ScenarioFileError(where(fileOption) + ": " + file + " lists no instances");
            }
        } else if (!dir.empty()) {
            std::error_code ec;
            for (auto it = fs::recursive_directory_iterator(dir, ec);
                 !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
                if (it->path().filename().string().starts_with(".")) { // hidden, as R's list.files
                    if (it->is_directory()) {
                        it.disable_recursion_pending();
                    }
                    continue;
                }
                if (it->is_regular_file()) {
                    out.push_back(it->path().string());
                }
            }
            if (ec) {
                throw ScenarioFileError(dirWhere + ": " + dir + " cannot be read");
            }
            if (out.empty()) {
                throw ScenarioFileError(dirWhere + ": " + dir + " holds no instances");
            }
            std::sort(out.begin(), out.end());
        }
        return out;
    };
    s.instances = readInstances("trainInstancesDir", "trainInstancesFile", "./Instances");
    require(!s.instances.empty(), "no instances (trainInstancesDir or trainInstancesFile)");
    s.testInstances = readInstances("testInstancesDir", "testInstancesFile", "");
    return s;
}

} // namespace dtf::core
