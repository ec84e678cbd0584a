// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DesignCost.h"
#include "core/design/DesignResult.h"
#include "core/design/DesignSettings.h"
#include "core/design/DesignTiming.h"
#include "core/design/RunFolder.h"
#include "core/evaluation/SimulationPool.h"
#include "core/learning/ApprenticeshipLearning.h"
#include "core/tuning/IteratedRace.h"

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <stop_token>
#include <string>

namespace dtf::core {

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

/// One design from demonstrations in its run folder (RunFolder; docs/model.md, "Apprenticeship learning",
/// "Design methods"): the apprenticeship loop(s) of its method, each iteration's race logged in the folder,
/// the learning record, and at the end the controller, its score on fresh seeds and what it cost.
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

    const std::string& folder() const { return folder_.path(); }
    const RunFolder& runFolder() const { return folder_; }
    const DesignSettings& settings() const { return settings_; }
    const Mission& mission() const { return mission_; }
    bool finished() const { return folder_.finished(); }

    void setThreads(int threads) { threads_ = threads; }
    /// Where the simulations run (default: threads of this process, setThreads of them). Not owned.
    void setPool(SimulationPool* pool) { pool_ = pool; }
    void onProgress(std::function<void(const DesignProgress&)> f) { progress_ = std::move(f); }
    /// Called after each apprenticeship iteration, with its loop (1 ...).
    void onIteration(std::function<void(int, const LearningIteration&)> f) { iteration_ = std::move(f); }
    void setStopToken(std::stop_token t) { stop_ = std::move(t); }

    /// Runs (or continues) the design; returns its result, or nothing when stopped by the stop token (the
    /// folder then resumes). Returns at once with the result of a finished run.
    std::optional<DesignResult> run();
    /// How busy the pool's slots were during the last run() (its share is in timing.json too).
    const SlotUsage& usage() const { return usage_; }

private:
    DemonstrationDesign(RunFolder folder, DesignSettings settings, Mission mission);
    std::optional<DesignResult> runLocked();
    /// The mission loop `loop` designs on: the whole mission, or DTF-2SO's sub-mission alone.
    Mission loopMission(int loop) const;
    std::vector<LearningIteration> runLoop(int loop, int loops);
    void record(int loop, const LearningIteration& it);
    DesignResult finish(const ControllerDescription& controller, const std::vector<KeptIteration>& best);
    /// This sitting's time added to the earlier sittings'.
    DesignTiming timingNow() const;
    void saveTiming(bool durable);

    RunFolder folder_;
    DesignSettings settings_;
    Mission mission_;
    int threads_ = 0;
    SimulationPool* pool_ = nullptr;
    SimulationPool* using_ = nullptr;            ///< pool_, or local_, once run() has begun
    std::shared_ptr<LocalSimulationPool> local_; ///< shared: a design is copied out of create() and open()
    int missionId_ = 0;                          ///< mission_ in using_
    std::function<void(const DesignProgress&)> progress_;
    std::function<void(int, const LearningIteration&)> iteration_;
    std::stop_token stop_;
    // The learning record's lines, and how many of them the file already held when the run began.
    std::vector<std::string> lines_;
    std::size_t persisted_ = 0;
    DesignTiming before_; ///< the sittings before this one
    DesignCost cost_;     ///< counted as the design runs
    long long used_ = 0;
    double start_ = 0.0;
    double startCpu_ = 0.0;       ///< this thread's CPU seconds when the sitting began
    double startPoolCpu_ = 0.0;   ///< the CPU seconds of its simulations then
    SlotUsage startUsage_;        ///< the pool's then
    SlotUsage usage_;             ///< the pool's during this sitting, as last saved
    double lastTimingSave_ = 0.0; ///< when timing.json was last rewritten
    long long runHere_ = 0;       ///< experiments run by this process (not replayed), for the time estimate
    sim::StateMachine leadIn_;    ///< DTF-2SO-seq: the best machine of the loop before
};

} // namespace dtf::core
