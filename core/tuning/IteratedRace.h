// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/tuning/Statistics.h"
#include "core/tuning/TuningSpace.h"
#include "sim/random/RandomGenerator.h"

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <stop_token>
#include <string>
#include <vector>

namespace dtf::core::tuning {

/// The options of the algorithm, with irace's names and defaults (iterated-frace.md §1.1).
struct Scenario {
    long long maxExperiments = 0; ///< the budget B, in target runs
    int digits = 4;               ///< decimals of real parameters
    int firstTest = 5;            ///< entries before the first elimination test
    int eachTest = 1;             ///< entries between tests
    bool elitist = true;
    int elitistNewInstances = 1;
    int elitistLimit = 2;  ///< stop a race after this many tests without elimination (0: never)
    int minNbSurvival = 0; ///< 0: floor(2 + log2 d)
    int nbIterations = 0;  ///< 0: floor(2 + log2 d), a minimum
    int mu = 5;
    double confidence = 0.95;
    bool softRestart = true;
    bool deterministic = false;  ///< each instance at most once
    bool sampleInstances = true; ///< shuffle the instance order
    std::uint64_t seed = 1;
    int parallel = 1; ///< target runs at a time (threads)
};

/// One target run: configuration (id from 1), entry (index into the instance/seed list), the instance
/// and seed it stands for, and the cost returned.
struct Experiment {
    int configuration = 0;
    int entry = 0;
    int instance = 0;
    std::uint64_t seed = 0;
    double cost = 0.0;
    bool operator==(const Experiment&) const = default;
};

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
    std::vector<int> elites;                   ///< ids of the final elites, best first
    std::vector<Configuration> configurations; ///< every configuration, id - 1
    std::vector<Experiment> experiments;       ///< in the order they were run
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

/// Iterated F-race as irace 3.5 does it (iterated-frace.md §1): iterations that each sample
/// configurations around the elites and race them with the Friedman test, elites carried from race to
/// race with their results.
///
/// Deterministic: the same seed gives the same experiments and elites whatever Scenario::parallel, since
/// every random draw happens on the calling thread and results are taken in configuration order.
/// Resumable: with a log file, every experiment is appended to it and flushed after each race step (so
/// a killed process loses nothing; synced to disk at most once a second), and a checkpoint file beside
/// it, written after every race step in one write that a kill cannot cut, says how far the run got; a
/// run given an existing log replays it (no target run for what the log holds) and continues exactly
/// where it stopped.
class IteratedRace {
public:
    IteratedRace(TuningSpace space, Scenario scenario, int instanceCount);
    ~IteratedRace();
    IteratedRace(const IteratedRace&) = delete;
    IteratedRace& operator=(const IteratedRace&) = delete;

    void onProgress(std::function<void(const TuningProgress&)> callback) { progress_ = std::move(callback); }
    /// Checked between race steps; a stopped run returns with `cancelled` and can be resumed from its log.
    void setStopToken(std::stop_token token) { stop_ = std::move(token); }
    /// The experiment log (JSON lines); `path + ".checkpoint"` is the checkpoint.
    void setLog(std::string path) { logPath_ = std::move(path); }

    /// Runs the target on Scenario::parallel threads.
    TuningResult run(const TargetFunction& target);
    /// Hands each race step's experiments to `target` at once (Scenario::parallel is then its business).
    TuningResult run(const BatchTargetFunction& target);

    /// irace's numbers, exposed for tests: N^iter and N^min for d free parameters; the minimum budget;
    /// and N_j, the configurations of iteration j given its budget B_j and the T_old entries seen so far.
    static int defaultIterations(int freeParameters);
    long long minimumBudget() const;
    int configurationsFor(int iteration, long long budget, int entriesSeen, int elites) const;

    /// The model updates of iterated-frace.md §1.7, exposed for tests. A categorical parameter's
    /// probabilities after an elite with value `chosen` goes into iteration j of `iterations`; a numeric
    /// spread after `newCount` configurations are about to be sampled.
    static void updateProbabilities(std::vector<double>& p, std::size_t chosen, int iteration, int iterations,
                                    int freeParameters, bool elitist);
    static double shrunkSigma(double sigma, int newCount, int freeParameters);

    /// Reads an experiment log back.
    static std::vector<Experiment> readLog(const std::string& path);

private:
    struct Model {
        std::vector<std::vector<double>> probabilities; ///< categorical: per value
        std::vector<double> sigma;                      ///< numeric and ordinal
        std::vector<double> sigmaInitial;
    };
    struct Entry {
        int instance = 0;
        std::uint64_t seed = 0;
    };

    void extendEntries(long long needed);
    Configuration sampleUniform();
    Configuration sampleFrom(int parent);
    Model initialModel() const;
    void updateModels(int iteration, int newCount);
    bool similar(const Configuration& a, const Configuration& b) const;
    int addConfiguration(Configuration c, int parent);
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
    sim::RandomGenerator rng_;
    int freeParameters_ = 0;
    int iterationsWanted_ = 0;
    int minimumSurvivors_ = 0;
    int muPrime_ = 0;

    std::vector<Entry> entries_;
    int nextEntry_ = 0; ///< first entry no race has used yet
    std::vector<Configuration> configurations_;
    std::vector<int> parents_;
    std::vector<std::vector<double>> results_; ///< per configuration, per entry; NaN: not run
    std::map<int, Model> models_;              ///< per elite id
    std::vector<int> elites_;
    long long used_ = 0;
    std::vector<Experiment> experiments_;

    // Resuming: what the log already holds, and what is still to be written.
    std::map<std::pair<int, int>, double> known_;
    std::size_t logged_ = 0;
    int switchesLogged_ = 0; ///< configurations whose switches the log holds
    std::string logPath_;
    std::function<void(const TuningProgress&)> progress_;
    std::stop_token stop_;
    bool cancelled_ = false;
    double startSeconds_ = 0.0;
    double lastSync_ = 0.0;
    std::FILE* log_ = nullptr; ///< the experiment log, open while running
    int checkpoint_ = -1;      ///< the checkpoint, open while running
};

} // namespace dtf::core::tuning
