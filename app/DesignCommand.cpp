// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/DesignCommand.h"

#include "app/Cluster.h"
#include "app/SlotReport.h"
#include "app/TerminalProgress.h"
#include "core/design/DemonstrationDesign.h"
#include "core/mission/MissionFile.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

namespace dtf::app {

namespace {
struct DesignOptions {
    std::string mission;
    std::string method;
    core::DesignBudget budget; // the paper's unless options say otherwise
    long long seed = 1;
    int threads = 0;
    std::string baselineFolder;
    bool warmStart = false;
    bool warmGiven = false; ///< --warm-start or --no-warm-start given; else the method's default
    std::string out;
    std::string resume;
    bool quiet = false;
};

/// "DTF-MO on AB, seed 1: L2 0.834 (d1 0.512, d2 0.658) on 10 fresh runs, best of iteration 3; ..."
std::string summary(const core::DesignResult& r, const std::string& folder, double seconds) {
    std::string s = std::string(core::methodLabel(r.method)) + " on " + r.mission + ", seed " +
                    std::to_string(r.seed) + ": ";
    char text[256];
    std::snprintf(text, sizeof text, "L2 %.4f (", r.score.l2);
    s += text;
    for (std::size_t k = 0; k < r.score.distances.size(); ++k) {
        std::snprintf(text, sizeof text, "%sd%zu %.4f", k ? ", " : "", k + 1, r.score.distances[k]);
        s += text;
    }
    s += ") on " + std::to_string(r.score.runs) + " fresh runs";
    for (const core::KeptIteration& b : r.best) {
        s += ", loop " + std::to_string(b.loop) + " best at iteration " + std::to_string(b.iteration);
    }
    s += "; " + std::to_string(r.experiments) + " experiments";
    if (seconds > 0) {
        s += " in " + base::formatDuration(seconds);
    }
    return s + " -> " + core::RunFolder(folder).controllerFile();
}

int design(const DesignOptions& o) {
    using namespace core;
    std::unique_ptr<DemonstrationDesign> run;
    try {
        if (!o.resume.empty()) {
            if (!o.out.empty() || !o.mission.empty() || !o.method.empty() || o.warmGiven) {
                std::cerr << "dtf design: --resume DIR takes its settings from the run in DIR: give no "
                             "--mission, --method, --warm-start or --out with it\n";
                return 2;
            }
            run = std::make_unique<DemonstrationDesign>(DemonstrationDesign::open(o.resume));
        } else {
            if (o.mission.empty() || o.out.empty()) {
                std::cerr << "dtf design: needs --mission FILE and --out DIR (or --resume DIR)\n";
                return 2;
            }
            const RecommendedMethod recommended = recommendedMethod();
            const auto method =
                o.method.empty() ? std::optional(recommended.method) : methodFromKey(o.method);
            if (!method) {
                std::cerr << "dtf design: --method: unknown method \"" << o.method
                          << "\" (known: mo, 2so, 2so-seq, mo-rank, manual)\n";
                return 2;
            }
            const core::Mission mission = core::MissionFile::load(o.mission);
            DesignSettings s;
            s.missionPath = o.mission;
            s.method = *method;
            s.budget = o.budget;
            s.seed = static_cast<std::uint64_t>(o.seed);
            s.baselineFolder = o.baselineFolder;
            // Unless told, the recommended method as recommended, and the paper's methods as the paper ran
            // them.
            s.warmStart = o.warmGiven ? o.warmStart : *method == recommended.method && recommended.warmStart;
            run = std::make_unique<DemonstrationDesign>(DemonstrationDesign::create(o.out, s, mission));
        }
    } catch (const core::MissionFileError& e) {
        std::cerr << "dtf design: " << e.what() << "\n";
        return 2;
    } catch (const DesignSettingsError& e) {
        std::cerr << "dtf design: " << e.what() << "\n";
        return 2;
    } catch (const RunFolderError& e) {
        std::cerr << "dtf design: " << e.what() << "\n";
        return 2;
    }
    run->setThreads(o.threads);
    if (Cluster* c = Cluster::current()) {
        run->setPool(c->pool(o.threads)); // null unless this is rank 0 of an MPI job
    }
    const std::string folder = run->folder();
    TerminalProgress progress(std::string(methodLabel(run->settings().method)) + " " + run->mission().name +
                              ": ");
    if (!o.quiet) {
        run->onProgress([&](const DesignProgress& p) { progress.show(p); });
    }
    StopOnSignal stop(Cluster::current());
    run->setStopToken(stop.token());
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = processCpuSeconds();
    std::optional<DesignResult> result;
    try {
        result = run->run();
    } catch (const core::ControllerFileError& e) {
        progress.done();
        std::cerr << "dtf design: " << e.what() << "\n";
        return 2;
    } catch (const RunFolderError& e) { // another process works on the folder
        progress.done();
        std::cerr << "dtf design: " << e.what() << "\n";
        return 2;
    } catch (const std::runtime_error& e) {
        progress.done();
        std::cerr << "dtf design: " << e.what() << "; what is done is in " << folder
                  << ": dtf design --resume " << folder << " continues it (with or without mpirun)\n";
        return 1;
    }
    progress.done();
    if (!result) {
        std::cerr << "dtf design: stopped; what is done is in " << folder << ": dtf design --resume "
                  << folder << " continues it\n";
        return 130;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << summary(*result, folder, seconds) << "\n";
    if (run->usage().slotCount > 0) { // a finished run opened again has no sitting to report
        std::cout << slotReport(run->usage(), processCpuSeconds() - cpuStart, seconds) << "\n";
    }
    return 0;
}
} // namespace

std::function<int()> addDesignCommand(CLI::App& dtf) {
    auto o = std::make_shared<DesignOptions>();
    CLI::App* cmd = dtf.add_subcommand(
        "design", "Design control software from a mission's demonstrations (apprenticeship learning with "
                  "Iterated F-race), into a run folder that --resume continues");
    cmd->add_option("--mission", o->mission, "The mission file (dtf-mission JSON)");
    cmd->add_option(
        "--method", o->method,
        "mo (DTF-MO), 2so (DTF-2SO), 2so-seq (DTF-2SO-seq, ours), mo-rank (DTF-MO-rank) or manual "
        "(default: " +
            std::string(core::methodKey(core::recommendedMethod().method)) + ", the recommended one)");
    cmd->add_option("--iterations", o->budget.iterations, "Apprenticeship-learning iterations (default 15)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--budget", o->budget.experimentsPerRace,
                    "Experiments per Iterated F-race run (default 100000)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--race-iterations", o->budget.raceIterations,
                    "irace's nbIterations per race (default: irace's, from the number of parameters)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--seed", o->seed, "Seed of the whole design (default 1)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--threads", o->threads,
                    "Simulations at a time (default: every core); under mpirun, per worker rank")
        ->check(CLI::Range(1, 4096));
    cmd->add_option("--estimation-runs", o->budget.estimationRuns,
                    "Simulations per estimate of mu (default 10)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--score-runs", o->budget.scoreRuns,
                    "Fresh-seed simulations scoring the result (default 10)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--baseline-folder", o->baselineFolder,
                    "manual: the hand-made machines (default: baseline/ beside the mission file)");
    cmd->add_flag("--warm-start,!--no-warm-start", o->warmStart,
                  std::string("Each race after a loop's first starts from the elites of the race before it "
                              "(default: ") +
                      (core::recommendedMethod().warmStart
                           ? "on for the recommended method, off for the others)"
                           : "off)"))
        ->each([o](const std::string&) { o->warmGiven = true; });
    cmd->add_option("--out", o->out, "The run folder to create (must not exist or be empty)");
    cmd->add_option("--resume", o->resume, "Continue the run in this folder (after a kill or a stop)");
    cmd->add_flag("--quiet", o->quiet, "No progress line on standard error");
    return [o]() -> int { return design(*o); };
}

} // namespace dtf::app
