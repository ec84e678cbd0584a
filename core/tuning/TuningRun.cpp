// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/TuningRun.h"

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
#include <mutex>
#include <optional>
#include <sys/resource.h>

namespace dtf::core {

namespace {

/// The scenario and the files it names, read and checked.
struct Inputs {
    ScenarioFile file;
    TuningSpace space;
    ForbiddenConfigurations forbidden;
    std::vector<Configuration> initial;
};

/// Reads the scenario and its files; nothing, after saying why on `err`, when they cannot be used.
std::optional<Inputs> read(const TuningRun::Options& o, std::ostream& err) {
    Inputs in;
    try {
        in.file = ScenarioFile::load(o.scenario);
        // Every option set to something dtf does not do, one line each, before anything runs.
        for (const ScenarioFile::Unsupported& u : in.file.unsupported) {
            err << "dtf tune: " << (o.ignoreUnsupported ? "warning: " : "") << in.file.describe(u)
                << (o.ignoreUnsupported ? "; ignored (--ignore-unsupported)" : "") << "\n";
        }
        if (!in.file.unsupported.empty() && !o.ignoreUnsupported) {
            err << "dtf tune: " << o.scenario
                << ": not run; remove these options, or add --ignore-unsupported to run without them\n";
            return std::nullopt;
        }
        in.space = TuningSpace::load(in.file.parameterFile);
        if (!in.file.forbiddenFile.empty()) {
            in.forbidden = ForbiddenConfigurations::load(in.file.forbiddenFile, in.space);
        }
        if (!in.file.configurationsFile.empty()) {
            AllowedConfigurations allowed =
                dropForbidden(loadInitialConfigurations(in.file.configurationsFile, in.space),
                              in.file.configurationsFile, in.forbidden);
            for (const std::string& warning : allowed.warnings) {
                err << "dtf tune: warning: " << warning << "\n";
            }
            in.initial = std::move(allowed.configurations);
        }
    } catch (const ScenarioFileError& e) {
        err << "dtf tune: " << e.what() << "\n";
        return std::nullopt;
    } catch (const ParameterFileError& e) {
        err << "dtf tune: " << e.what() << "\n";
        return std::nullopt;
    } catch (const ForbiddenFileError& e) {
        err << "dtf tune: " << e.what() << "\n";
        return std::nullopt;
    } catch (const ConfigurationsFileError& e) {
        err << "dtf tune: " << e.what() << "\n";
        return std::nullopt;
    }
    return in;
}

/// "# iteration 2: 120 of 400 experiments used, best so far 7 (mean cost 1.234), about 3 s left".
std::string progressLine(const TuningProgress& p) {
    char line[512]; // room for the longest: a seconds estimate of 309 digits
    std::snprintf(
        line, sizeof line,
        "# iteration %d: %lld of %lld experiments used, best so far %d (mean cost %.6g), about %.0f s left",
        p.iteration, p.used, p.budget, p.best, p.bestMeanCost, p.estimatedSecondsLeft);
    return line;
}

/// The CPU time of this process alone: the target runs are child processes, not counted.
double cpuSecondsSelf() {
    rusage self{};
    getrusage(RUSAGE_SELF, &self);
    return static_cast<double>(self.ru_utime.tv_sec + self.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(self.ru_utime.tv_usec + self.ru_stime.tv_usec);
}

} // namespace

int TuningRun::run(std::ostream& out, std::ostream& err) const {
    const Options& o = options_;
    std::optional<Inputs> in = read(o, err);
    if (!in) {
        return kBadInput;
    }
    ScenarioFile& file = in->file;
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
        err << "dtf tune: " << log << " exists (a run's log): add --resume to continue it, or remove it\n";
        return kBadInput;
    }
    IteratedRace race(in->space, file.scenario, static_cast<int>(file.instances.size()));
    race.setLog(log);
    race.setForbidden(in->forbidden);
    race.setInitialConfigurations(in->initial);
    // Notes come from the target runner's threads, progress from this one: one line at a time.
    std::mutex errMutex;
    int lastIteration = 0;
    if (!quiet) {
        race.onProgress([&](const TuningProgress& p) {
            if (p.iteration != lastIteration) {
                lastIteration = p.iteration;
                const std::lock_guard lock(errMutex);
                err << progressLine(p) << "\n";
            }
        });
    }
    const auto retryNote = [&](const std::string& text) {
        if (file.quiet) {
            return; // irace's quiet silences its notes too
        }
        const std::lock_guard lock(errMutex);
        err << iraceNote(text) << "\n";
    };
    TargetRunner runner(file.targetRunner, file.execDir, file.instances, in->space, file.scenario.digits);
    runner.setRetries(file.targetRunnerRetries, retryNote);
    TuningResult result;
    const auto start = std::chrono::steady_clock::now();
    try {
        result = race.run(std::cref(runner));
    } catch (const std::invalid_argument& e) {
        err << "dtf tune: " << o.scenario << ": " << e.what() << "\n";
        return kBadInput;
    } catch (const TargetRunnerError& e) {
        err << "dtf tune: " << e.what() << " (the run so far is in " << log << "; --resume continues it)\n";
        return kFailed;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // The testing phase (irace's testInstancesDir / testInstancesFile): outside the budget, after the tuning.
    const std::vector<int> tested = file.testInstances.empty()
                                        ? std::vector<int>{}
                                        : elitesToTest(result, file.testNbElites, file.testIterationElites);
    if (result.elites.empty() && !result.cancelled) {
        err << "dtf tune: " << o.scenario << ": no race could run: the budget per iteration is too small "
            << "for nbConfigurations = " << file.scenario.nbConfigurations
            << " (irace stops the same way: \"not enough budget to enforce the value of "
               "nbConfigurations\")\n";
        return kBadInput;
    }
    EliteTest test;
    if (!tested.empty()) {
        TargetRunner testRunner(file.targetRunner, file.execDir, file.testInstances, in->space,
                                file.scenario.digits);
        testRunner.setRetries(file.targetRunnerRetries, retryNote);
        testRunner.setInstanceIdSuffix("t"); // irace's ids of test instances: 1t, 2t, ...
        try {
            test = testElites(tested, result, static_cast<int>(file.testInstances.size()), file.scenario.seed,
                              file.scenario.parallel, std::cref(testRunner));
        } catch (const TargetRunnerError& e) {
            err << "dtf tune: testing: " << e.what() << " (the tuning itself is complete in " << log << ")\n";
            return kFailed;
        }
    }
    const TuningReport report{.space = in->space,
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
        out << report.json().dump(1) << "\n";
    } else if (!file.quiet) { // the scenario's quiet: as irace, nothing printed (the log and --json hold it)
        report.print(out);
    }
    return kDone;
}

} // namespace dtf::core
