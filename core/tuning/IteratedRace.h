// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/RandomGenerator.h"
#include "core/tuning/ExperimentLog.h"
#include "core/tuning/ForbiddenConfigurations.h"
#include "core/tuning/RaceBudget.h"
#include "core/tuning/SamplingModel.h"
#include "core/tuning/Scenario.h"
#include "core/tuning/Statistics.h"
#include "core/tuning/TuningSpace.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stop_token>
#include <string>
#include <vector>

namespace dtf::core {

/// Where a run stands, for a progress bar: experiments used of the budget, iteration, race step, alive
/// configurations, the best so far (its id and mean cost on its entries) and a time estimate.
struct TuningProgress {
    long long used = 0;
    long long budget = 0;
    int iteration = 0;
    int raceStep = 0;
    int alive = 0;
    int best = 0;
    double bestMeanCost = 0.0;
    double elapsedSeconds = 0.0;
    double estimatedSecondsLeft = 0.0;
};

struct TuningResult {
    std::vector<int> elites;                       ///< ids of the final elites, best first
    std::vector<Configuration> configurations;     ///< every configuration, id - 1
    std::vector<Experiment> experiments;           ///< in the order they were run
    std::vector<std::vector<int>> iterationElites; ///< per completed iteration, its elites, best first
    long long used = 0;
    int iterations = 0;
    bool cancelled = false;
    const Configuration& best() const { return configurations[static_cast<std::size_t>(elites.front() - 1)]; }
};

/// The cost of a configuration on an instance with a seed (to minimise; +infinity rejects it). Called
/// from several threads at once when Scenario::parallel > 1.
using TargetFunction =
    std::function<double(const Configuration&, int configurationId, int instance, std::uint64_t seed)>;

/// One experiment of a race step, for a target that runs a whole step at once (on MPI ranks, say).
struct ExperimentRequest {
    const Configuration* configuration = nullptr;
    int configurationId = 0;
    int instance = 0;
    std::uint64_t seed = 0;
};

/// The costs of a race step's experiments, element i for request i.
using BatchTargetFunction = std::function<std::vector<double>(const std::vector<ExperimentRequest>&)>;

/// Iterated F-race as irace 3.5 does it (docs/iterated-frace.md): iterations that each sample
/// configurations around the elites (SamplingModel) and race them with the Friedman test, elites carried
/// from race to race with their results, the budget split as RaceBudget says.
///
/// Deterministic: the same seed gives the same experiments and elites whatever Scenario::parallel, since
/// every random draw happens on the calling thread and results are taken in configuration order.
/// Resumable: with a log file (ExperimentLog), a run given an existing log replays it (no target run for
/// what the log holds) and continues exactly where it stopped.
class IteratedRace {
public:
    IteratedRace(TuningSpace space, Scenario scenario, int instanceCount);
    ~IteratedRace();
    IteratedRace(const IteratedRace&) = delete;
    IteratedRace& operator=(const IteratedRace&) = delete;

    void onProgress(std::function<void(const TuningProgress&)> callback) { progress_ = std::move(callback); }
    /// Checked between race steps, and after a step's target returns (a stop requested while it ran drops
    /// the step); a stopped run returns with `cancelled` and can be resumed from its log.
    void setStopToken(std::stop_token token) { stop_ = std::move(token); }
    /// The experiment log (JSON lines); `path + ".checkpoint"` is the checkpoint.
    void setLog(std::string path) { logPath_ = std::move(path); }
    /// Configurations that are never sampled nor evaluated (irace's forbiddenFile); a forbidden draw is drawn
    /// again.
    void setForbidden(ForbiddenConfigurations forbidden) { forbidden_ = std::move(forbidden); }
    /// irace's initial configurations (its configurationsFile): ids 1, 2, ... in this order, raced first in
    /// the first iteration, which samples only the rest of its configurations. Each must be valid and not
    /// forbidden (std::invalid_argument otherwise: drop forbidden ones before, naming them).
    void setInitialConfigurations(std::vector<Configuration> initial) { initial_ = std::move(initial); }

    /// Runs the target on Scenario::parallel threads.
    TuningResult run(const TargetFunction& target);
    /// Hands each race step's experiments to `target` at once (Scenario::parallel is then its business).
    TuningResult run(const BatchTargetFunction& target);

    const RaceBudget& budget() const { return budget_; }

private:
    struct Entry {
        int instance = 0;
        std::uint64_t seed = 0;
    };

    void extendEntries(long long needed);
    void updateModels(int iteration, int newCount);
    /// The new configurations of an iteration after the first, and their parents.
    std::pair<std::vector<Configuration>, std::vector<int>> sampleNew(int count);
    int addConfiguration(Configuration c, int parent);
    /// `draw()` again while its configuration is forbidden (irace resamples them).
    template <typename Draw>
    Configuration allowed(const Draw& draw);
    /// One race over `race` (ids); returns the alive ones ranked, best first.
    std::vector<int> race(std::vector<int> race, long long budget, int iteration,
                          const BatchTargetFunction& target);
    void runStep(const std::vector<int>& ids, int entry, const BatchTargetFunction& target);
    double result(int id, int entry) const;
    /// The costs of configurations `ids` (columns) on entries `rows`, for the race's tests and ranking.
    BlockDesign blockDesign(const std::vector<int>& ids, const std::vector<int>& rows) const;
    void commitStep(int iteration, int step);
    void report(int iteration, int step, const std::vector<int>& alive);

    TuningSpace space_;
    Scenario scenario_;
    int instanceCount_;
    base::RandomGenerator rng_;
    RaceBudget budget_;
    int iterationsWanted_ = 0; ///< grows past the budget's iterations while the budget lasts

    std::vector<Entry> entries_;
    int nextEntry_ = 0; ///< first entry no race has used yet
    std::vector<Configuration> configurations_;
    std::vector<int> parents_;
    std::vector<std::vector<double>> results_; ///< per configuration, per entry; NaN: not run
    std::map<int, SamplingModel> models_;      ///< per elite id
    std::vector<int> elites_;
    std::vector<std::vector<int>> iterationElites_;
    ForbiddenConfigurations forbidden_;
    std::vector<Configuration> initial_;
    long long used_ = 0;
    std::vector<Experiment> experiments_;

    // Resuming: what the log already holds (replayed instead of run).
    std::map<std::pair<int, int>, double> known_;
    std::string logPath_;
    std::unique_ptr<ExperimentLog> log_;
    std::function<void(const TuningProgress&)> progress_;
    std::stop_token stop_;
    bool cancelled_ = false;
    double startSeconds_ = 0.0;
};

} // namespace dtf::core
