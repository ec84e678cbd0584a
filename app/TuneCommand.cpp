// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/TuneCommand.h"

#include "core/tuning/EliteTesting.h"
#include "core/tuning/ForbiddenConfigurations.h"
#include "core/tuning/InitialConfigurations.h"
#include "core/tuning/IraceNote.h"
#include "core/tuning/IteratedRace.h"
#include "core/tuning/ScenarioFile.h"
#include "core/tuning/TargetRunner.h"
#include "core/tuning/TuningReport.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <sys/resource.h>

namespace dtf::app {

namespace {
struct TuneOptions {
    std::string scenario;
    std::string log;
    bool resume = false;
    int parallel = 0;
    long long seed = -1;
    bool json = false;
    bool quiet = false;
    bool ignoreUnsupported = false;
};

/// The CPU time of this process alone: the target runs are child processes, not counted.
double cpuSecondsSelf() {
    rusage self{};
    getrusage(RUSAGE_SELF, &self);
    return static_cast<double>(self.ru_utime.tv_sec + self.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(self.ru_utime.tv_usec + self.ru_stime.tv_usec);
}

int tune(const TuneOptions& o) {
    using namespace core;
    ScenarioFile file;
    TuningSpace space;
    ForbiddenConfigurations forbidden;
    std::vector<Configuration> initial;
    try {
        file = ScenarioFile::load(o.scenario);
        // Every option set to something dtf does not do, one line each, before anything runs.
        for (const ScenarioFile::Unsupported& u : file.unsupported) {
            std::cerr << "dtf tune: " << (o.ignoreUnsupported ? "warning: " : "") << file.describe(u)
                      << (o.ignoreUnsupported ? "; ignored (--ignore-unsupported)" : "") << "\n";
        }
        if (!file.unsupported.empty() && !o.ignoreUnsupported) {
            std::cerr << "dtf tune: " << o.scenario
                      << ": not run; remove these options, or add --ignore-unsupported to run without them\n";
            return 2;
        }
        space = TuningSpace::load(file.parameterFile);
        if (!file.forbiddenFile.empty()) {
            forbidden = ForbiddenConfigurations::load(file.forbiddenFile, space);
        }
        if (!file.configurationsFile.empty()) {
            AllowedConfigurations allowed =
                dropForbidden(loadInitialConfigurations(file.configurationsFile, space),
                              file.configurationsFile, forbidden);
            for (const std::string& warning : allowed.warnings) {
                std::cerr << "dtf tune: warning: " << warning << "\n";
            }
            initial = std::move(allowed.configurations);
        }
    } catch (const ScenarioFileError& e) {
        std::cerr << "dtf tune: " << e.what() << "\n";
        return 2;
    } catch (const ParameterFileError& e) {
        std::cerr << "dtf tune: " << e.what() << "\n";
        return 2;
    } catch (const ForbiddenFileError& e) {
        std::cerr << "dtf tune: " << e.what() << "\n";
        return 2;
    } catch (const ConfigurationsFileError& e) {
        std::cerr << "dtf tune: " << e.what() << "\n";
        return 2;
    }
    const bool quiet = o.quiet || file.quiet;
    if (o.parallel > 0) {
        file.scenario.parallel = o.parallel;
    }
    if (o.seed >= 0) {
        file.scenario.seed = static_cast<std::uint64_t>(o.seed);
    }
    const std::string log =
        o.log.empty() ? (std::filesystem::path(file.execDir) / "dtf-tune.log").string() : o.log;
    if (std::filesystem::exists(log) && !o.resume) {
        std::cerr << "dtf tune: " << log
                  << " exists (a run's log): add --resume to continue it, or remove it\n";
        return 2;
    }
    IteratedRace race(space, file.scenario, static_cast<int>(file.instances.size()));
    race.setLog(log);
    race.setForbidden(forbidden);
    race.setInitialConfigurations(initial);
    int lastIteration = 0;
    if (!quiet) {
        race.onProgress([&](const TuningProgress& p) {
            if (p.iteration != lastIteration) {
                lastIteration = p.iteration;
                std::fprintf(stderr,
                             "# iteration %d: %lld of %lld experiments used, best so far %d (mean cost "
                             "%.6g), about %.0f s left\n",
                             p.iteration, p.used, p.budget, p.best, p.bestMeanCost, p.estimatedSecondsLeft);
            }
        });
    }
    std::mutex noteMutex;
    const auto retryNote = [&](const std::string& text) {
        if (file.quiet) {
            return; // irace's quiet silences its notes too
        }
        const std::lock_guard lock(noteMutex);
        std::cerr << iraceNote(text) << "\n";
    };
    TargetRunner runner(file.targetRunner, file.execDir, file.instances, space, file.scenario.digits);
    runner.setRetries(file.targetRunnerRetries, retryNote);
    TuningResult result;
    const auto start = std::chrono::steady_clock::now();
    try {
        result = race.run(std::cref(runner));
    } catch (const std::invalid_argument& e) {
        std::cerr << "dtf tune: " << o.scenario << ": " << e.what() << "\n";
        return 2;
    } catch (const TargetRunnerError& e) {
        std::cerr << "dtf tune: " << e.what() << " (the run so far is in " << log
                  << "; --resume continues it)\n";
        return 1;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // The testing phase (irace's testInstancesDir / testInstancesFile): outside the budget, after the tuning.
    const std::vector<int> tested = file.testInstances.empty()
                                        ? std::vector<int>{}
                                        : elitesToTest(result, file.testNbElites, file.testIterationElites);
    if (result.elites.empty() && !result.cancelled) {
        std::cerr << "dtf tune: " << o.scenario
                  << ": no race could run: the budget per iteration is too small "
                  << "for nbConfigurations = " << file.scenario.nbConfigurations
                  << " (irace stops the same way: \"not enough budget to enforce the value of "
                     "nbConfigurations\")\n";
        return 2;
    }
    EliteTest test;
    if (!tested.empty()) {
        TargetRunner testRunner(file.targetRunner, file.execDir, file.testInstances, space,
                                file.scenario.digits);
        testRunner.setRetries(file.targetRunnerRetries, retryNote);
        testRunner.setInstanceIdSuffix("t");
        try {
            test = testElites(tested, result, static_cast<int>(file.testInstances.size()), file.scenario.seed,
                              file.scenario.parallel, std::cref(testRunner));
        } catch (const TargetRunnerError& e) {
            std::cerr << "dtf tune: testing: " << e.what() << " (the tuning itself is complete in " << log
                      << ")\n";
            return 1;
        }
    }
    const TuningReport report{.space = space,
                              .result = result,
                              .digits = file.scenario.digits,
                              .seconds = seconds,
                              .cpuSecondsSelf = cpuSecondsSelf(),
                              .log = log,
                              .testNbElites = file.testNbElites,
                              .testIterationElites = file.testIterationElites,
                              .hasTestInstances = !file.testInstances.empty(),
                              .test = std::move(test)};
    if (o.json) {
        std::cout << report.json().dump(1) << "\n";
    } else if (!file.quiet) { // the scenario's quiet: as irace, nothing printed (the log and --json hold it)
        report.print(std::cout);
    }
    return 0;
}
} // namespace

std::function<int()> addTuneCommand(CLI::App& dtf) {
    auto o = std::make_shared<TuneOptions>();
    CLI::App* cmd =
        dtf.add_subcommand("tune", "Iterated F-race on an irace scenario: the same parameter file, target "
                                   "runner and instances as irace, the final elites printed as irace does");
    cmd->add_option("--scenario", o->scenario, "The irace scenario file")->required();
    cmd->add_option("--log", o->log,
                    "The experiment log (default dtf-tune.log in execDir); also the checkpoint");
    cmd->add_flag("--resume", o->resume, "Continue the run whose log is given (after a kill or a stop)");
    cmd->add_option("--parallel", o->parallel, "Target runs at a time (default: the scenario's parallel)")
        ->check(CLI::Range(1, 4096));
    cmd->add_option("--seed", o->seed, "Seed (default: the scenario's)")->check(CLI::NonNegativeNumber);
    cmd->add_flag("--json", o->json, "Print the final elites as JSON");
    cmd->add_flag("--quiet", o->quiet, "No progress lines on standard error");
    cmd->add_flag("--ignore-unsupported", o->ignoreUnsupported,
                  "Run even when the scenario sets irace options dtf does not support (each is named in a "
                  "warning); without it such a scenario is refused");
    return [o]() -> int { return tune(*o); };
}

} // namespace dtf::app
