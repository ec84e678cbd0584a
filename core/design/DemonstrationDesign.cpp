// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/design/DemonstrationDesign.h"

#include "base/AtomicFile.h"
#include "base/FolderLock.h"
#include "base/JsonFile.h"
#include "core/Version.h"
#include "core/control/FsmString.h"
#include "core/control/ParameterSpace.h"
#include "core/design/DesignCost.h"
#include "core/design/ManualBaseline.h"
#include "core/design/RaceDesigner.h"
#include "core/evaluation/Evaluation.h"
#include "core/mission/MissionFile.h"
#include "core/tuning/SamplingModel.h"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>

namespace dtf::core {

namespace fs = std::filesystem;

namespace {
// The streams of seeds a design draws from, all derived from its one seed.
constexpr int kInitialStream = 1000;  // + loop: the random PFSM of iteration 0
constexpr int kRaceStream = 2000;     // + 100 loop + iteration: the race's seed
constexpr int kEstimateStream = 3000; // + loop: the simulations that estimate mu(pi)
constexpr int kScoreStream = 4000;    // the fresh simulations that score the result

/// CPU seconds of this process, all its threads (the simulations of a local pool run here).
double cpuSeconds() {
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Unwinds the apprenticeship loop when the stop token stops a race.
struct Stopped {};

nlohmann::json iterationJson(int loop, const LearningIteration& it) {
    return {
        {"loop", loop}, {"iteration", it.iteration}, {"weights", it.weights}, {"margins", it.margins},
        {"mu", it.mu},  {"distances", it.distances}, {"l2", it.l2},           {"controller", it.controller}};
}

nlohmann::json readJson(const std::string& path) {
    try {
        return base::loadJson(path);
    } catch (const base::JsonFileError& e) {
        throw RunFolderError(e.what());
    }
}
} // namespace

DemonstrationDesign::DemonstrationDesign(std::string folder, DesignSettings settings, Mission mission)
    : folder_(std::move(folder)), settings_(std::move(settings)), mission_(std::move(mission)) {
}

std::string DemonstrationDesign::path(const std::string& name) const {
    return (fs::path(folder_) / name).string();
}

DemonstrationDesign DemonstrationDesign::create(const std::string& folder, const DesignSettings& settings,
                                                const Mission& mission) {
    settings.check(mission);
    DesignSettings s = settings;
    if (s.method == DesignMethod::Manual && s.baselineFolder.empty()) {
        // Found now, so that a mission without machines is refused before anything is written.
        try {
            s.baselineFolder = baselineFolderFor(mission, s.missionPath);
        } catch (const ControllerFileError& e) {
            throw DesignSettingsError(std::string("--method manual: ") + e.what());
        }
    }
    std::error_code ec;
    if (fs::exists(fs::path(folder) / "settings.json")) {
        throw RunFolderError(folder + " holds another run (its settings.json): continue it with --resume " +
                             folder + ", or choose another --out");
    }
    if (fs::exists(folder) && !(fs::is_directory(folder) && fs::is_empty(folder, ec))) {
        throw RunFolderError(folder + " exists and is not an empty folder: choose another --out");
    }
    fs::create_directories(fs::path(folder) / "races", ec);
    if (ec) {
        throw RunFolderError(folder + ": cannot create the run folder (" + ec.message() + ")");
    }
    DemonstrationDesign d(folder, s, mission);
    try {
        MissionFile::save(mission, d.path("mission.json"));
        nlohmann::json j = s.json();
        j["program"] = std::string(programVersion());
        // Written last: a folder with settings.json is a run that can be resumed.
        base::AtomicFile::writeAll(d.path("settings.json"), j.dump(2) + "\n");
    } catch (const std::runtime_error& e) {
        throw RunFolderError(folder + ": " + e.what());
    }
    return d;
}

DemonstrationDesign DemonstrationDesign::open(const std::string& folder) {
    const std::string settingsPath = (fs::path(folder) / "settings.json").string();
    if (!fs::exists(settingsPath)) {
        throw RunFolderError(folder + " holds no design run (no settings.json)");
    }
    DesignSettings s = DesignSettings::fromJson(readJson(settingsPath), settingsPath);
    Mission m = MissionFile::load((fs::path(folder) / "mission.json").string());
    s.check(m);
    DemonstrationDesign d(folder, s, m);
    d.persisted_ = readIterations(folder).size();
    d.persistedAtOpen_ = d.persisted_;
    return d;
}

bool DemonstrationDesign::finished() const {
    return fs::exists(path("result.json"));
}

nlohmann::json DemonstrationDesign::readResult(const std::string& folder) {
    return readJson((fs::path(folder) / "result.json").string());
}

std::vector<nlohmann::json> DemonstrationDesign::readIterations(const std::string& folder) {
    std::vector<nlohmann::json> out;
    std::ifstream in(fs::path(folder) / "iterations.jsonl");
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty()) {
            out.push_back(nlohmann::json::parse(line));
        }
    }
    return out;
}

Mission DemonstrationDesign::loopMission(int loop) const {
    if (!designsPerSubMission(settings_.method)) {
        return mission_;
    }
    Mission m = mission_.alone(static_cast<std::size_t>(loop - 1));
    if (settings_.method == DesignMethod::TwoSoSeq && loop > 1) {
        // The loop before's controller runs its own sub-mission first; this loop's experiments start where
        // it leaves the swarm when the walls change, the poses the switch hands this loop's controller.
        const Mission before = mission_.alone(static_cast<std::size_t>(loop - 2));
        m.leadIn = LeadIn{parseFsmString(leadInController_), before.walls, before.start, before.duration};
    }
    return m;
}

void DemonstrationDesign::record(int loop, const LearningIteration& it) {
    lines_.push_back(iterationJson(loop, it).dump());
    if (lines_.size() > persisted_) { // a resumed run rewrites nothing it had already written
        std::string text;
        for (const std::string& l : lines_) {
            text += l + "\n";
        }
        base::AtomicFile::writeAll(path("iterations.jsonl"), text);
        persisted_ = lines_.size();
    }
    if (iteration_) {
        iteration_(loop, it);
    }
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
    const auto estimate = [&](const std::string& fsm) {
        EvaluationSettings es;
        es.runs = settings_.budget.estimationRuns;
        es.seed = runSeed(settings_.seed, kEstimateStream + loop);
        ControllerDescription c;
        c.first = parseFsmString(fsm);
        const Evaluation ev = evaluate(pool, missionId, mission, c, es);
        std::vector<std::vector<double>> mu;
        for (const SubMissionScore& s : ev.subMissions) {
            mu.push_back(s.mean);
        }
        return mu;
    };
    const long long total = static_cast<long long>(loops) * settings_.budget.experimentsPerLoop();
    std::vector<Configuration> elites; // the last race's, for a warm start
    const auto design = [&](const std::vector<std::vector<double>>& weights, int iteration) {
        Scenario scenario = settings_.raceScenario();
        scenario.seed = runSeed(settings_.seed, kRaceStream + 100 * loop + iteration);
        RaceDesigner race(pool, missionId, mission, scenario, settings_.objective());
        race.setLog(path("races/loop-" + std::to_string(loop) + "-iteration-" + std::to_string(iteration) +
                         ".jsonl"));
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
        elites = out.elites;
        return out.fsm;
    };
    // The initial random machine: drawn as the races draw their first configurations.
    base::RandomGenerator rng(runSeed(settings_.seed, kInitialStream + loop));
    const ParameterSpace& machines = ParameterSpace::tuttiFrutti();
    const std::string initial = formatFsmString(
        machines.toMachine(sampleUniform(machines.space(), rng, settings_.raceScenario().digits)));
    ApprenticeshipLearning al(expert, estimate, design);
    return al.run(initial, settings_.budget.iterations,
                  [&](const LearningIteration& it) { record(loop, it); });
}

nlohmann::json DemonstrationDesign::finish(const ControllerDescription& controller,
                                           const nlohmann::json& best) {
    EvaluationSettings es;
    es.runs = settings_.budget.scoreRuns;
    es.seed = runSeed(settings_.seed, kScoreStream);
    const Evaluation ev = evaluate(*using_, missionId_, mission_, controller, es);
    nlohmann::json score;
    score["runs"] = es.runs;
    for (const SubMissionScore& s : ev.subMissions) {
        score["subMissions"].push_back(s.label);
        score["distances"].push_back(s.distance);
    }
    score["l2"] = ev.l2;
    nlohmann::json r;
    r["format"] = "dtf-design-result";
    r["version"] = 1;
    r["mission"] = mission_.name;
    r["method"] = std::string(methodKey(settings_.method));
    r["methodLabel"] = std::string(methodLabel(settings_.method));
    r["seed"] = settings_.seed;
    r["iterations"] = settings_.method == DesignMethod::Manual ? 0 : settings_.budget.iterations;
    r["budget"] = settings_.method == DesignMethod::Manual ? 0 : settings_.budget.experimentsPerRace;
    r["experiments"] = used_;
    r["best"] = best;
    r["controller"] = controller.json();
    r["score"] = score;
    controller.save(path("controller.json"));
    // How long it took goes beside the result, not in it: a resumed run's result is the same file.
    base::AtomicFile::writeAll(path("timing.json"),
                               nlohmann::json{{"seconds", seconds() - start_},
                                              {"cpuSecondsHere", cpuSeconds() - startCpu_},
                                              {"experimentsRunHere", runHere_},
                                              {"threads", threads_},
                                              {"resumed", persistedAtOpen_ > 0}}
                                       .dump(2) +
                                   "\n");
    // What the design spent, kept beside the result so it outlives the race logs it is counted from.
    DesignCost::record(folder_);
    // Written last: its presence marks a finished run.
    base::AtomicFile::writeAll(path("result.json"), r.dump(2) + "\n");
    return r;
}

nlohmann::json DemonstrationDesign::run() {
    if (finished()) {
        return readResult(folder_);
    }
    // One process at a time writes a run folder; the lock goes when this returns or the process dies.
    std::optional<base::FolderLock> lock;
    try {
        lock.emplace(folder_);
    } catch (const base::FolderLockError& e) {
        throw RunFolderError(e.what());
    }
    if (finished()) { // by another process, just before the lock was ours
        return readResult(folder_);
    }
    // A failure is kept beside the run with its reason (the GUI lists the run as failed, not as stopped); a
    // later attempt starts by forgetting it.
    std::error_code ec;
    fs::remove(path("failure.json"), ec);
    try {
        return runLocked();
    } catch (const std::exception& e) {
        try {
            base::AtomicFile::writeAll(path("failure.json"),
                                       nlohmann::json{{"reason", e.what()}}.dump(2) + "\n");
        } catch (const std::exception&) { // the folder itself may be what failed: the error says it already
        }
        throw;
    }
}

std::string DemonstrationDesign::failure(const std::string& folder) {
    const fs::path file = fs::path(folder) / "failure.json";
    if (!fs::exists(file) || fs::exists(fs::path(folder) / "result.json")) {
        return {};
    }
    try {
        return base::loadJson(file.string()).value("reason", std::string("unknown reason"));
    } catch (const base::JsonFileError& e) {
        return e.what();
    }
}

nlohmann::json DemonstrationDesign::runLocked() {
    start_ = seconds();
    startCpu_ = cpuSeconds();
    std::unique_ptr<LocalSimulationPool> local;
    if (pool_ == nullptr) {
        local = std::make_unique<LocalSimulationPool>(threads_);
    }
    using_ = pool_ != nullptr ? pool_ : local.get();
    missionId_ = using_->addMission(mission_);
    lines_.clear();
    used_ = 0;
    runHere_ = 0;
    if (settings_.method == DesignMethod::Manual) {
        return finish(manualBaseline(mission_, settings_.baselineFolder), nlohmann::json::array());
    }
    const int loops = designsPerSubMission(settings_.method) ? 2 : 1;
    try {
        std::vector<LearningIteration> bests;
        nlohmann::json best = nlohmann::json::array();
        for (int loop = 1; loop <= loops; ++loop) {
            const auto history = runLoop(loop, loops);
            const LearningIteration& b = ApprenticeshipLearning::best(history);
            bests.push_back(b);
            leadInController_ = b.controller;
            best.push_back(
                {{"loop", loop}, {"iteration", b.iteration}, {"l2", b.l2}, {"controller", b.controller}});
        }
        ControllerDescription controller;
        controller.first = parseFsmString(bests[0].controller);
        if (loops == 2) {
            controller.second = parseFsmString(bests[1].controller);
        }
        controller.note = std::string(methodLabel(settings_.method)) + " design of mission " + mission_.name +
                          ", seed " + std::to_string(settings_.seed);
        return finish(controller, best);
    } catch (const Stopped&) {
        return nlohmann::json();
    }
}

} // namespace dtf::core
