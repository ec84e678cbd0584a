// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/ScenarioOptions.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace dtf::core {

namespace {

using enum OptionStatus;

constexpr ScenarioOption kOptions[] = {
    {"scenarioFile", "./scenario.txt", NoEffect, "the file names itself"},
    {"execDir", "./", Honoured, "the folder the target runner runs in (default: the scenario file's folder)"},
    {"parameterFile", "./parameters.txt", Honoured, "the parameter space, read as irace reads it"},
    {"forbiddenExps", "", Refused, "it is an R object set from R code; a scenario file gives forbiddenFile"},
    {"forbiddenFile", "", Honoured,
     "configurations never sampled nor run; forbidden initial configurations are dropped with a warning"},
    {"initConfigurations", "", Refused,
     "it is an R object set from R code; a scenario file gives configurationsFile"},
    {"configurationsFile", "", Honoured, "initial configurations, raced first in the first iteration"},
    {"logFile", "./irace.Rdata", Refused,
     "dtf writes its own log (JSON lines, dtf tune --log), not irace's R data file"},
    {"recoveryFile", "", Refused, "dtf resumes a run from its own log (dtf tune --resume)"},
    {"instances", "", Refused,
     "it is an R object set from R code; a scenario file gives trainInstancesDir or trainInstancesFile"},
    {"trainInstancesDir", "./Instances", Honoured,
     "the folder of the instances: every file in it, or the folder before each line of trainInstancesFile"},
    {"trainInstancesFile", "", Honoured, "the instances, one a line"},
    {"sampleInstances", "1", Honoured, "the instances in a new random order at each pass"},
    {"testInstancesDir", "", Honoured, "the folder of the test instances, as trainInstancesDir"},
    {"testInstancesFile", "", Honoured, "the test instances, one a line; with any, the testing phase runs"},
    {"testInstances", "", Refused,
     "it is an R object set from R code; a scenario file gives testInstancesDir or testInstancesFile"},
    {"testNbElites", "1", Honoured, "how many elites the testing phase runs"},
    {"testIterationElites", "0", Honoured, "the testing phase runs the elites of every iteration"},
    {"testType", "", InPart, "dtf races with the Friedman test (F-test) only, not the t-tests"},
    {"firstTest", "5", Honoured, "entries before the first elimination test"},
    {"eachTest", "1", Honoured, "entries between elimination tests"},
    {"targetRunner", "./target-runner", Honoured,
     "the program that runs one experiment, called as irace calls it"},
    {"targetRunnerLauncher", "", Refused,
     "dtf starts the target runner itself; call the launcher from the target runner"},
    {"targetRunnerLauncherArgs", "{targetRunner} {targetRunnerArgs}", NoEffect,
     "only with targetRunnerLauncher"},
    {"targetRunnerRetries", "0", Honoured, "a failed call is made again up to this many times"},
    {"targetRunnerData", "", Refused, "it is an R object passed to an R target runner"},
    {"targetRunnerParallel", "", Refused,
     "it is an R function; dtf runs `parallel` target runners at a time itself"},
    {"targetEvaluator", "", Refused,
     "dtf takes each cost from the target runner's own output; have the target runner print the cost"},
    {"deterministic", "0", Honoured, "each instance is used at most once"},
    {"maxExperiments", "0", Honoured, "the budget, in target runs (required)"},
    {"maxTime", "0", Refused, "dtf has no time budget; give the budget as maxExperiments"},
    {"budgetEstimation", "0.02", NoEffect, "only with maxTime"},
    {"minMeasurableTime", "0.01", NoEffect, "only with maxTime"},
    {"parallel", "0", Honoured, "target runs at a time (dtf tune --parallel overrides it)"},
    {"loadBalancing", "1", Refused, "dtf always hands the next experiment to the first free thread"},
    {"mpi", "0", Refused,
     "dtf tune runs target runners on this machine (parallel); dtf design and dtf experiment run under "
     "mpirun"},
    {"batchmode", "0", Refused,
     "dtf tune runs target runners on this machine (parallel), not through a batch queue"},
    {"digits", "4", Honoured, "decimals of real values"},
    {"quiet", "0", Honoured, "nothing printed: no progress, no notes, no final elites"},
    {"debugLevel", "0", Refused,
     "dtf prints its progress on standard error (--quiet silences it) and every experiment in its log"},
    {"seed", "NA", Honoured, "the tuner's seed (default 1; dtf tune --seed overrides it)"},
    {"softRestart", "1", Honoured, "the models widened when sampling gives nearly identical configurations"},
    {"softRestartThreshold", "", Honoured, "how near is nearly identical (default 10^-digits)"},
    {"elitist", "1", Honoured, "elites carried from race to race with their results"},
    {"elitistNewInstances", "1", Honoured, "new entries run first in each elitist race from iteration 2"},
    {"elitistLimit", "2", Honoured,
     "a race ends after this many tests in a row without elimination (0: never)"},
    {"repairConfiguration", "", Refused, "it is an R function; use forbiddenFile"},
    {"capping", "0", Refused, "dtf has no adaptive capping: it races on costs alone"},
    {"cappingType", "median", NoEffect, "only with capping"},
    {"boundType", "candidate", NoEffect, "only with capping"},
    {"boundMax", "0", Refused, "dtf passes no bound to the target runner"},
    {"boundDigits", "0", NoEffect, "only with capping"},
    {"boundPar", "1", NoEffect, "only with capping"},
    {"boundAsTimeout", "1", NoEffect, "only with capping"},
    {"postselection", "0", Refused, "dtf has no post-selection race"},
    {"aclib", "0", Refused, "dtf reads a plain cost, not ACLib's output format"},
    {"nbIterations", "0", Honoured, "the iterations (0: floor(2 + log2 d), then only a minimum)"},
    {"nbExperimentsPerIteration", "0", Honoured,
     "the budget of an iteration (0: from the budget left), never above what is left"},
    {"minNbSurvival", "0", Honoured, "the survivors that end a race (0: floor(2 + log2 d))"},
    {"nbConfigurations", "0", Honoured,
     "the configurations of a race, when its budget allows (0: from the budget)"},
    {"mu", "5", Honoured,
     "in the configurations of iteration j: B_j / (max(mu, firstTest) + eachTest min(5, j))"},
    {"confidence", "0.95", Honoured, "the confidence level of the elimination tests"},
};

/// Edit distance, letter case aside.
std::size_t distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

} // namespace

std::span<const ScenarioOption> scenarioOptions() {
    return kOptions;
}

const ScenarioOption* findScenarioOption(std::string_view name) {
    for (const ScenarioOption& o : kOptions) {
        if (o.name == name) {
            return &o;
        }
    }
    return nullptr;
}

std::string_view closestScenarioOption(std::string_view name) {
    std::string_view closest;
    std::size_t best = 3;
    for (const ScenarioOption& o : kOptions) {
        if (const std::size_t d = distance(name, o.name); d < best) {
            best = d;
            closest = o.name;
        }
    }
    return closest;
}

} // namespace dtf::core
