// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/TuneCommand.h"

#include "core/tuning/IteratedRace.h"
#include "core/tuning/ScenarioFile.h"
#include "core/tuning/TargetRunner.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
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
};

int tune(const TuneOptions& o) {
    using namespace core;
    ScenarioFile file;
    TuningSpace space;
    try {
        file = ScenarioFile::load(o.scenario);
        space = TuningSpace::load(file.parameterFile);
    } catch (const ScenarioFileError& e) {
        std::cerr << "dtf tune: " << e.what() << "\n";
        return 2;
    } catch (const ParameterFileError& e) {
        std::cerr << "dtf tune: " << e.what() << "\n";
        return 2;
    }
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
    int lastIteration = 0;
    if (!o.quiet) {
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
    const TargetRunner runner(file.targetRunner, file.execDir, file.instances, space, file.scenario.digits);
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
    if (o.json) {
        nlohmann::json j;
        j["experiments"] = result.used;
        j["iterations"] = result.iterations;
        j["seconds"] = seconds;
        // The tuner's own CPU time, without the target runs (they are child processes).
        rusage self{};
        getrusage(RUSAGE_SELF, &self);
        j["cpuSecondsSelf"] = static_cast<double>(self.ru_utime.tv_sec + self.ru_stime.tv_sec) +
                              1e-6 * static_cast<double>(self.ru_utime.tv_usec + self.ru_stime.tv_usec);
        j["log"] = log;
        for (int id : result.elites) {
            const Configuration& c = result.configurations[static_cast<std::size_t>(id - 1)];
            nlohmann::json values;
            for (std::size_t i = 0; i < c.size(); ++i) {
                if (!c[i].isNa()) {
                    values[space.parameters()[i].name] =
                        TuningSpace::format(c[i], space.parameters()[i].type, file.scenario.digits);
                }
            }
            j["elites"].push_back({{"id", id},
                                   {"values", values},
                                   {"commandLine", space.commandLine(c, file.scenario.digits)}});
        }
        std::cout << j.dump(1) << "\n";
        return 0;
    }
    // As irace prints its final elites.
    std::cout << "# " << result.used << " experiments in " << result.iterations << " iterations, " << seconds
              << " s\n";
    std::cout << "# Best configurations (first number is the configuration ID; listed from best to worst "
                 "according to "
                 "the sum of ranks):\n";
    std::cout << "    ";
    for (const TuningParameter& p : space.parameters()) {
        std::cout << " " << p.name;
    }
    std::cout << "\n";
    for (int id : result.elites) {
        const Configuration& c = result.configurations[static_cast<std::size_t>(id - 1)];
        std::cout << id;
        for (std::size_t i = 0; i < c.size(); ++i) {
            std::cout << " " << TuningSpace::format(c[i], space.parameters()[i].type, file.scenario.digits);
        }
        std::cout << "\n";
    }
    std::cout << "# Best configurations as commandlines (first number is the configuration ID; same order as "
                 "above):\n";
    for (int id : result.elites) {
        std::cout << id << "  "
                  << space.commandLine(result.configurations[static_cast<std::size_t>(id - 1)],
                                       file.scenario.digits)
                  << "\n";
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
    return [o]() -> int { return tune(*o); };
}

} // namespace dtf::app
