// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"
#include "core/design/DesignSettings.h"
#include "core/evaluation/SimulationPool.h"
#include "core/learning/ApprenticeshipLearning.h"
#include "core/tuning/IteratedRace.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <stdexcept>
#include <stop_token>
#include <string>

namespace dtf::core {

/// A run folder that cannot be used: holds another run, holds no run, cannot be written.
class RunFolderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Where a design stands, for a progress line or bar.
struct DesignProgress {
    int loop = 1; ///< the apprenticeship loop (DTF-2SO has one per sub-mission)
    int loops = 1;
    int iteration = 0; ///< the apprenticeship iteration whose race runs (1 ...)
    int iterations = 0;
    TuningProgress race;
    long long used = 0; ///< experiments of the whole design, done
    long long budget = 0;
    double elapsedSeconds = 0.0;
    double estimatedSecondsLeft = 0.0;
};

/// One design from demonstrations in its run folder (docs/model.md, "Apprenticeship learning", "Design
/// methods"):
///
///     settings.json      what decides the result (mission, method, budgets, seed) and the program version
///     mission.json       the mission as it was when the run began
///     iterations.jsonl   one line per apprenticeship iteration: loop, iteration, w, t, mu, d, L2, controller
///     races/             each race's experiment log and checkpoint (written after every race step)
///     controller.json    the final controller (dtf-controller)
///     result.json        the final result: the best iteration(s) and the score on fresh seeds
///     failure.json       why the last attempt failed (gone once an attempt starts again)
///     .lock              held by the process working on the run (base::FolderLock)
///
/// A killed run resumes from its folder to the same result file as an uninterrupted one: finished races
/// replay from their logs, the interrupted one continues from its checkpoint, and everything else is
/// recomputed from the same seeds. The number of threads does not change any result.
class DemonstrationDesign {
public:
    /// Begins a new run in `folder`, which must not exist or be empty: nothing is overwritten.
    static DemonstrationDesign create(const std::string& folder, const DesignSettings& settings,
                                      const Mission& mission);
    /// Opens the run in `folder` to continue it.
    static DemonstrationDesign open(const std::string& folder);

    const std::string& folder() const { return folder_; }
    const DesignSettings& settings() const { return settings_; }
    const Mission& mission() const { return mission_; }
    /// Whether result.json exists: the run is complete.
    bool finished() const;

    void setThreads(int threads) { threads_ = threads; }
    /// Where the simulations run (default: threads of this process, setThreads of them). Not owned.
    void setPool(SimulationPool* pool) { pool_ = pool; }
    void onProgress(std::function<void(const DesignProgress&)> f) { progress_ = std::move(f); }
    /// Called after each apprenticeship iteration, with its loop (1 ...).
    void onIteration(std::function<void(int, const LearningIteration&)> f) { iteration_ = std::move(f); }
    void setStopToken(std::stop_token t) { stop_ = std::move(t); }

    /// Runs (or continues) the design; returns the content of result.json, or a null json when stopped
    /// by the stop token (the folder then resumes). Returns at once with the result of a finished run.
    nlohmann::json run();

    static nlohmann::json readResult(const std::string& folder);
    /// Why the run in `folder` failed (failure.json, written when run() ends in an error), or empty when it
    /// did not, or has finished since.
    static std::string failure(const std::string& folder);
    static std::vector<nlohmann::json> readIterations(const std::string& folder);

private:
    DemonstrationDesign(std::string folder, DesignSettings settings, Mission mission);
    std::string path(const std::string& name) const;
    nlohmann::json runLocked();
    /// The mission loop `loop` designs on: the whole mission, or DTF-2SO's sub-mission alone.
    Mission loopMission(int loop) const;
    std::vector<LearningIteration> runLoop(int loop, int loops);
    void record(int loop, const LearningIteration& it);
    nlohmann::json finish(const ControllerDescription& controller, const nlohmann::json& best);

    std::string folder_;
    DesignSettings settings_;
    Mission mission_;
    int threads_ = 0;
    SimulationPool* pool_ = nullptr;
    SimulationPool* using_ = nullptr; ///< pool_, or a local pool while run() runs
    int missionId_ = 0;               ///< mission_ in using_
    std::function<void(const DesignProgress&)> progress_;
    std::function<void(int, const LearningIteration&)> iteration_;
    std::stop_token stop_;
    // The iteration lines, and how many of them the file already held when the run began.
    std::vector<std::string> lines_;
    std::size_t persisted_ = 0;
    std::size_t persistedAtOpen_ = 0;
    long long used_ = 0;
    double start_ = 0.0;
    double startCpu_ = 0.0;        ///< this process's CPU seconds (all threads) when the run began
    long long runHere_ = 0;        ///< experiments run by this process (not replayed), for the time estimate
    std::string leadInController_; ///< DTF-2SO-seq: the best controller of the loop before
};

} // namespace dtf::core
