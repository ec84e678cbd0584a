// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/DemonstrationDesign.h"

#include "base/CpuTime.h"
#include "core/control/FsmString.h"
#include "core/control/ParameterSpace.h"
#include "core/design/DesignSeeds.h"
#include "core/design/ManualBaseline.h"
#include "core/design/RaceDesigner.h"
#include "core/evaluation/Evaluation.h"
#include "core/tuning/SamplingModel.h"

#include <chrono>
#include <memory>

namespace dtf::core {

namespace {
/// How often a running design rewrites its timing, so that a killed sitting still counts.
constexpr double kTimingEvery = 10.0; // seconds

double seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Unwinds the apprenticeship loop when the stop token stops a race.
struct Stopped {};
} // namespace

DemonstrationDesign::DemonstrationDesign(RunFolder folder, DesignSettings settings, Mission mission)
    : folder_(std::move(folder)), settings_(std::move(settings)), mission_(std::move(mission)) {
}

DemonstrationDesign DemonstrationDesign::create(const std::string& folder, const DesignSettings& settings,
                                                const Mission& mission) {
    settings.check(mission);
    DesignSettings s = settings;
    if (s.method == DesignMethod::Manual && s.baselineFolder.empty()) {
        // Found now, so that a mission without machines is refused before anything is written.
        if (const std::string problem = manualBaselineProblem(mission, s.missionPath); !problem.empty()) {
            throw DesignSettingsError(problem);
        }
        s.baselineFolder = baselineFolderFor(mission, s.missionPath);
    }
    return DemonstrationDesign(RunFolder::create(folder, s, mission), s, mission);
}

DemonstrationDesign DemonstrationDesign::open(const std::string& folder) {
    RunFolder f(folder);
    DesignSettings s = f.settings();
    if (!f.finished()) {
        f.checkSimulatorModel();
    }
    Mission m = f.mission();
    s.check(m);
    DemonstrationDesign d(f, s, m);
    d.persisted_ = f.iterations().size();
    return d;
}

Mission DemonstrationDesign::loopMission(int loop) const {
    if (!designsPerSubMission(settings_.method)) {
        return mission_;
    }
    Mission m = mission_.alone(static_cast<std::size_t>(loop - 1));
    if (settings_.method == DesignMethod::TwoSoSeq && loop > 1) {
        // The loop before's machine runs its own sub-mission first; this loop's experiments start where it
        // leaves the swarm when the walls change, the poses the switch hands this loop's machine.
        const Mission before = mission_.alone(static_cast<std::size_t>(loop - 2));
        m.leadIn = LeadIn{leadIn_, before.walls, before.start, before.duration};
    }
    return m;
}

void DemonstrationDesign::record(int loop, const LearningIteration& it) {
    lines_.push_back(RunFolder::iterationLine(loop, it));
    if (lines_.size() > persisted_) { // a resumed run rewrites nothing it had already written
        folder_.writeIterations(lines_);
        persisted_ = lines_.size();
    }
    if (iteration_) {
        iteration_(loop, it);
    }
}

DesignTiming DemonstrationDesign::timingNow() const {
    DesignTiming t = before_;
    t.seconds += seconds() - start_;
    // Its own thread's and its simulations' (counted by its pool): designs sharing a process count only
    // theirs.
    t.cpuSeconds += base::threadCpuSeconds() - startCpu_;
    if (using_ == nullptr) {
        return t;
    }
    t.cpuSeconds += using_->ownCpuSeconds() - startPoolCpu_;
    t.experimentsRun += runHere_;
    t.sittings += 1;
    t.threads = threads_;
    const SlotUsage u = using_->usage().since(startUsage_);
    t.slotSeconds += u.slotSeconds();
    t.busySlotSeconds += u.busySeconds;
    return t;
}

void DemonstrationDesign::saveTiming(bool durable) {
    if (using_ != nullptr) {
        usage_ = using_->usage().since(startUsage_);
    }
    folder_.writeTiming(timingNow(), durable);
    lastTimingSave_ = seconds();
}

std::vector<LearningIteration> DemonstrationDesign::runLoop(int loop, int loops) {
    const Mission mission = loopMission(loop);
    SimulationPool& pool = *using_;
    // The whole mission is in the pool already (run() put it there for the final score).
    const int missionId = designsPerSubMission(settings_.method) ? pool.addMission(mission) : missionId_;
    std::vector<std::vector<double>> expert;
    for (const SubMission& s : mission.subMissions) {
        expert.push_back(demonstrationMean(mission, s));
    }
    const auto estimate = [&](const sim::StateMachine& machine) {
        EvaluationSettings es;
        es.runs = settings_.budget.estimationRuns;
        es.seed = DesignSeeds::estimate(settings_.seed, loop);
        ControllerDescription c;
        c.first = machine;
        const Evaluation ev = evaluate(pool, missionId, mission, c, es);
        cost_.simulate(es.runs, mission.duration, &DesignCost::estimateSeconds);
        std::vector<std::vector<double>> mu;
        for (const SubMissionScore& s : ev.subMissions) {
            mu.push_back(s.mean);
        }
        return mu;
    };
    const long long total = static_cast<long long>(loops) * settings_.budget.experimentsPerLoop();
    std::vector<Configuration> elites; // the last race's, for a warm start
    std::set<std::uint64_t> raceSeeds; // the simulation seeds of this loop's races: a lead-in each
    const auto design = [&](const std::vector<std::vector<double>>& weights, int iteration) {
        Scenario scenario = settings_.raceScenario();
        scenario.seed = DesignSeeds::race(settings_.seed, loop, iteration);
        RaceDesigner race(pool, missionId, mission, scenario, settings_.objective());
        race.setLog(folder_.raceLog(loop, iteration));
        race.setStopToken(stop_);
        if (settings_.warmStart) {
            race.setInitialConfigurations(elites);
        }
        long long lastUsed = 0;
        double lastTime = seconds();
        race.onProgress([&](const TuningProgress& p) {
            // Replayed steps take no time: count only what ran here towards the time estimate.
            const double now = seconds();
            const long long done = p.used - lastUsed;
            if (done > 0 && now - lastTime > 1e-5 * static_cast<double>(done)) {
                runHere_ += done;
            }
            lastUsed = p.used;
            lastTime = now;
            if (now - lastTimingSave_ > kTimingEvery) {
                saveTiming(false);
            }
            if (!progress_) {
                return;
            }
            DesignProgress d;
            d.loop = loop;
            d.loops = loops;
            d.iteration = iteration;
            d.iterations = settings_.budget.iterations;
            d.race = p;
            d.used = used_ + p.used;
            d.budget = total;
            d.elapsedSeconds = now - start_;
            const double perExperiment = runHere_ > 0 ? (now - start_) / static_cast<double>(runHere_) : 0.0;
            d.estimatedSecondsLeft = perExperiment * static_cast<double>(total - d.used);
            progress_(d);
        });
        const RaceDesigner::Outcome out = race.design(weights);
        if (out.cancelled) {
            throw Stopped{};
        }
        used_ += out.used;
        cost_.experiments += out.used;
        cost_.simulate(out.simulations, mission.duration, &DesignCost::raceSeconds);
        raceSeeds.insert(out.seeds.begin(), out.seeds.end());
        elites = out.elites;
        return out.machine;
    };
    // The initial random machine: drawn as the races draw their first configurations.
    base::RandomGenerator rng(DesignSeeds::initial(settings_.seed, loop));
    const ParameterSpace& machines = ParameterSpace::tuttiFrutti();
    const sim::StateMachine initial =
        machines.toMachine(sampleUniform(machines.space(), rng, settings_.raceScenario().digits));
    ApprenticeshipLearning al(expert, estimate, design);
    std::vector<LearningIteration> history =
        al.run(initial, settings_.budget.iterations, [&](const LearningIteration& it) { record(loop, it); });
    if (mission.leadIn) {
        // One lead-in per seed the loop asked for: its races' and its estimates' (the same in every
        // iteration).
        const Mission before = mission.leadInMission();
        cost_.simulate(static_cast<long long>(raceSeeds.size()) + settings_.budget.estimationRuns,
                       before.duration, &DesignCost::leadInSeconds);
    }
    return history;
}

DesignResult DemonstrationDesign::finish(const ControllerDescription& controller,
                                         const std::vector<KeptIteration>& best) {
    EvaluationSettings es;
    es.runs = settings_.budget.scoreRuns;
    es.seed = DesignSeeds::score(settings_.seed);
    const Evaluation ev = evaluate(*using_, missionId_, mission_, controller, es);
    // The score first in the cost, as its count always began.
    DesignCost cost;
    cost.simulate(es.runs, mission_.duration, &DesignCost::scoreSeconds);
    cost.experiments = cost_.experiments;
    cost.simulations += cost_.simulations;
    cost.raceSeconds = cost_.raceSeconds;
    cost.estimateSeconds = cost_.estimateSeconds;
    cost.leadInSeconds = cost_.leadInSeconds;
    DesignResult r;
    r.mission = mission_.name;
    r.method = settings_.method;
    r.seed = settings_.seed;
    const bool manual = settings_.method == DesignMethod::Manual;
    r.iterations = manual ? 0 : settings_.budget.iterations;
    r.budget = manual ? 0 : settings_.budget.experimentsPerRace;
    r.experiments = used_;
    r.best = best;
    r.controller = controller;
    r.score.runs = es.runs;
    r.score.seed = es.seed;
    r.score.seeds = ev.seeds;
    for (const SubMissionScore& s : ev.subMissions) {
        r.score.subMissions.push_back(s.label);
        r.score.distances.push_back(s.distance);
    }
    r.score.l2 = ev.l2;
    saveTiming(true);
    folder_.writeFinish(r, cost);
    return r;
}

std::optional<DesignResult> DemonstrationDesign::run() {
    if (finished()) {
        return folder_.result();
    }
    // One process at a time writes a run folder; the lock goes when this returns or the process dies.
    const std::unique_ptr<base::FolderLock> lock = folder_.lock();
    if (finished()) { // by another process, just before the lock was ours
        return folder_.result();
    }
    // A failure is kept beside the run with its reason (the GUI lists the run as failed, not as stopped); a
    // later attempt starts by forgetting it.
    folder_.clearFailure();
    try {
        return runLocked();
    } catch (const std::exception& e) {
        try {
            saveTiming(true);
            folder_.writeFailure(e.what());
        } catch (const std::exception&) { // the folder itself may be what failed: the error says it already
        }
        throw;
    }
}

std::optional<DesignResult> DemonstrationDesign::runLocked() {
    start_ = seconds();
    startCpu_ = base::threadCpuSeconds();
    lastTimingSave_ = start_;
    before_ = folder_.timing().value_or(DesignTiming{});
    // Kept until the next sitting, so that a failure's timing (run()) can still read the pool.
    using_ = nullptr;
    local_.reset();
    if (pool_ == nullptr) {
        local_ = std::make_unique<LocalSimulationPool>(threads_);
    }
    using_ = pool_ != nullptr ? pool_ : local_.get();
    startPoolCpu_ = using_->ownCpuSeconds();
    startUsage_ = using_->usage();
    missionId_ = using_->addMission(mission_);
    lines_.clear();
    used_ = 0;
    runHere_ = 0;
    cost_ = DesignCost{};
    if (settings_.method == DesignMethod::Manual) {
        return finish(manualBaseline(mission_, settings_.baselineFolder), {});
    }
    const int loops = designsPerSubMission(settings_.method) ? 2 : 1;
    try {
        std::vector<KeptIteration> best;
        for (int loop = 1; loop <= loops; ++loop) {
            const auto history = runLoop(loop, loops);
            const LearningIteration& b = ApprenticeshipLearning::best(history);
            leadIn_ = b.machine;
            best.push_back({loop, b.iteration, b.l2, b.machine});
        }
        ControllerDescription controller;
        controller.first = best[0].machine;
        if (loops == 2) {
            controller.second = best[1].machine;
        }
        controller.note = std::string(methodLabel(settings_.method)) + " design of mission " + mission_.name +
                          ", seed " + std::to_string(settings_.seed);
        return finish(controller, best);
    } catch (const Stopped&) {
        saveTiming(true);
        return std::nullopt;
    }
}

} // namespace dtf::core
