// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Designs from demonstrations: settings that cannot work are refused before anything is written; the same
// seed gives the same design on 1 or 2 threads; a run stopped in its second iteration resumes to the same
// result file; the result is the iteration of smallest L2; the experiment protocol skips what is done and
// writes its results. (tst_rewardlearning checks what the rewards learn.)
#include "base/AtomicFile.h"
#include "base/FolderLock.h"
#include "base/JsonFile.h"
#include "base/ReadFile.h"
#include "core/control/FsmString.h"
#include "core/design/DemonstrationDesign.h"
#include "core/design/DesignCost.h"
#include "core/design/ManualBaseline.h"
#include "core/design/RaceDesigner.h"
#include "core/design/RunFolder.h"
#include "core/evaluation/Evaluation.h"
#include "core/evaluation/MissionRun.h"
#include "core/evaluation/RecordedRun.h"
#include "core/experiment/ExperimentProtocol.h"
#include "core/experiment/ExperimentReport.h"
#include "core/experiment/ResultsTable.h"
#include "core/mission/MissionFile.h"
#include "core/mission/MissionIdentity.h"
#include "core/tuning/ExperimentLog.h"
#include "sim/Simulation.h"
#include "sim/SimulatorModel.h"
#include "tests/ShippedMissions.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <stop_token>
#include <unistd.h>

using namespace dtf;
using namespace dtf::core;
namespace fs = std::filesystem;

using dtf::test::shipped;

namespace {

std::string text(const std::string& path) {
    return dtf::base::readFile(path).value_or("<missing " + path + ">");
}

using dtf::test::shortDE;

/// Two iterations of one-iteration races of 60 experiments, on a mission that is no file's content (the
/// short DE): no mission file named.
DesignSettings tiny(DesignMethod method) {
    DesignSettings s;
    s.method = method;
    s.budget = {2, 60, 1, 2, 2}; // iterations, experiments per race, race iterations, estimation, score runs
    s.seed = 7;
    return s;
}

/// tiny() of a method key, "+warm" after it for a warm start ("2so-seq+warm").
DesignSettings tiny(const QString& key) {
    const bool warm = key.endsWith(QStringLiteral("+warm"));
    DesignSettings s = tiny(*methodFromKey(key.left(warm ? key.size() - 5 : key.size()).toStdString()));
    s.warmStart = warm;
    return s;
}

/// The switches a race log gives for configuration `id` (with its first experiment).
std::string loggedSwitches(const std::string& log, int id) {
    std::ifstream in(log);
    std::string line;
    while (std::getline(in, line)) {
        const nlohmann::json j = nlohmann::json::parse(line);
        if (j["configuration"] == id && j.contains("switches")) {
            return j["switches"];
        }
    }
    return {};
}

DesignResult runIn(const std::string& folder, const DesignSettings& s, const core::Mission& m, int threads) {
    DemonstrationDesign d = DemonstrationDesign::create(folder, s, m);
    d.setThreads(threads);
    const std::optional<DesignResult> r = d.run();
    if (!r) {
        throw std::logic_error("the design stopped");
    }
    return *r;
}

std::vector<IterationRecord> iterationsOf(const std::string& folder) {
    return RunFolder(folder).iterations();
}

std::string fsm(const sim::StateMachine& m) {
    return core::formatFsmString(m);
}

/// Counts what is asked of the simulator: the simulations and their seconds, a lead-in mission's jobs
/// with one lead-in per seed asked for (as MissionRun keeps them).
class CountingPool final : public SimulationPool {
public:
    int addMission(const Mission& m) override {
        missions_.push_back(m);
        seeds_.emplace_back();
        return inner_.addMission(m);
    }
    std::vector<RunFeatures> run(const std::vector<SimulationJob>& jobs, std::stop_token stop) override {
        for (const SimulationJob& j : jobs) {
            const Mission& m = missions_[static_cast<std::size_t>(j.mission)];
            ++simulations;
            seconds += m.duration;
            if (m.leadIn && seeds_[static_cast<std::size_t>(j.mission)].insert(j.seed).second) {
                ++simulations;
                seconds += m.leadIn->duration;
            }
        }
        return inner_.run(jobs, stop);
    }
    std::string describe() const override { return inner_.describe(); }

    long long simulations = 0;
    double seconds = 0.0;

private:
    LocalSimulationPool inner_{2};
    std::vector<Mission> missions_;
    std::vector<std::set<std::uint64_t>> seeds_;
};

} // namespace

class TestDesign : public QObject {
    Q_OBJECT

private slots:
    void subMissionAlone();
    void refusedSettings_data();
    void refusedSettings();
    void occupiedFolderIsNotOverwritten();
    void aRunGoesOnOnlyOnItsSimulatorModel();
    void designsOfTwoSimulatorModelsArePooledWithAWarning();
    void csvNamesEachVariant();
    void sameSeedSameDesignOnOneOrTwoThreads_data();
    void sameSeedSameDesignOnOneOrTwoThreads();
    void stoppedInSecondIterationResumesToSameResult_data();
    void stoppedInSecondIterationResumesToSameResult();
    void manualBaselineIsTheShippedMachines();
    void manualBaselineForAMissionSavedAnywhere();
    void runFolderIsLockedWhileARunWorks();
    void rankPairsShareOneSimulation();
    void leadInStartsWhereItsControllerLeavesTheSwarm();
    void sequentialSecondLoopSeesTheFirstLoopsSwarm();
    void protocolSkipsWhatIsDoneAndWritesResults();
    void protocolSideBySideIsTheSameAsOneAtATime_data();
    void protocolSideBySideIsTheSameAsOneAtATime();
    void medianTableNamesTheLowestAndItsSignificance();
    void costIsWhatTheDesignSimulated_data();
    void costIsWhatTheDesignSimulated();
    void warmStartRacesTheElitesOfTheRaceBefore();
};

void TestDesign::subMissionAlone() {
    const core::Mission ab = core::MissionFile::load(shipped("AB"));
    for (std::size_t k = 0; k < 2; ++k) {
        const core::Mission one = ab.alone(k);
        QCOMPARE(one.subMissions.size(), std::size_t{1});
        QCOMPARE(one.subMissions[0].label, ab.subMissions[k].label);
        QCOMPARE(one.duration, 60.0);
        QCOMPARE(one.subMissions[0].end, 60.0);
        QCOMPARE(one.subMissions[0].demonstrations.size(), ab.subMissions[k].demonstrations.size());
        // Walls red (then blue) except the green corner, from the first step of each.
        const sim::Arena arena = one.arena();
        std::vector<sim::Colour> at0(arena.blocks().size()), at59(arena.blocks().size());
        arena.schedule().coloursAt(0.0, at0.data(), static_cast<int>(at0.size()));
        arena.schedule().coloursAt(59.9, at59.data(), static_cast<int>(at59.size()));
        QVERIFY(at0 == at59);
        const sim::Colour other = k == 0 ? sim::Colour::Red : sim::Colour::Blue;
        QCOMPARE(std::count(at0.begin(), at0.end(), sim::Colour::Green), std::ptrdiff_t{4});
        QCOMPARE(std::count(at0.begin(), at0.end(), other), std::ptrdiff_t{20});
    }
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, ab.alone(2));
}

void TestDesign::refusedSettings_data() {
    QTest::addColumn<QString>("mission");
    QTest::addColumn<QString>("method");
    QTest::addColumn<int>("iterations");
    QTest::addColumn<long long>("budget");
    QTest::addColumn<QString>("message");
    QTest::newRow("composite method, one sub-mission") << "A"
                                                       << "mo" << 15 << 100000LL << "has 1";
    QTest::newRow("2so, one sub-mission") << "A"
                                          << "2so" << 15 << 100000LL << "two sub-missions";
    QTest::newRow("budget below one race") << "AB"
                                           << "mo" << 15 << 1000LL << "at least 1350";
    QTest::newRow("rank budget below one race") << "AB"
                                                << "mo-rank" << 15 << 5000LL << "below one race";
    QTest::newRow("no iterations") << "AB"
                                   << "2so" << 0 << 100000LL << "--iterations";
}

void TestDesign::refusedSettings() {
    QFETCH(QString, mission);
    QFETCH(QString, method);
    QFETCH(int, iterations);
    QFETCH(long long, budget);
    QFETCH(QString, message);
    QTemporaryDir tmp;
    const std::string folder = (fs::path(tmp.path().toStdString()) / "run").string();
    DesignSettings s;
    s.missionPath = shipped(mission.toStdString());
    s.method = *methodFromKey(method.toStdString());
    s.budget.iterations = iterations;
    s.budget.experimentsPerRace = budget;
    try {
        DemonstrationDesign::create(folder, s, core::MissionFile::load(s.missionPath));
        QFAIL("accepted");
    } catch (const DesignSettingsError& e) {
        QVERIFY2(std::string(e.what()).find(message.toStdString()) != std::string::npos, e.what());
    }
    QVERIFY(!fs::exists(folder)); // nothing written
}

void TestDesign::occupiedFolderIsNotOverwritten() {
    QTemporaryDir tmp;
    const std::string folder = tmp.path().toStdString() + "/run";
    const core::Mission m = shortDE();
    DemonstrationDesign::create(folder, tiny(DesignMethod::Mo), m);
    const std::string before = text(folder + "/settings.json");
    DesignSettings other = tiny(DesignMethod::TwoSo);
    other.seed = 99;
    try {
        DemonstrationDesign::create(folder, other, m);
        QFAIL("accepted");
    } catch (const RunFolderError& e) {
        QVERIFY2(std::string(e.what()).find("holds another run") != std::string::npos, e.what());
    }
    QCOMPARE(text(folder + "/settings.json"), before);
    // A folder with anything else in it is not a place for a run either.
    const std::string stranger = tmp.path().toStdString() + "/stranger";
    fs::create_directories(stranger);
    dtf::base::AtomicFile::writeAll(stranger + "/notes.txt", "mine\n");
    QVERIFY_THROWS_EXCEPTION(RunFolderError, DemonstrationDesign::create(stranger, other, m));
    QCOMPARE(text(stranger + "/notes.txt"), std::string("mine\n"));
    QVERIFY_THROWS_EXCEPTION(RunFolderError, DemonstrationDesign::open(stranger));
    // A run never names a mission file whose content is not the mission it runs (unsaved edits).
    DesignSettings named = tiny(DesignMethod::Mo);
    named.missionPath = shipped("DE");
    const std::string edited = tmp.path().toStdString() + "/edited";
    try {
        DemonstrationDesign::create(edited, named, m);
        QFAIL("accepted");
    } catch (const DesignSettingsError& e) {
        QVERIFY2(std::string(e.what()).find("is not the content of " + shipped("DE")) != std::string::npos,
                 e.what());
    }
    QVERIFY(!fs::exists(edited));
}

void TestDesign::rankPairsShareOneSimulation() {
    // The rank-based race's instances 2i and 2i+1 are the two sub-missions of one simulation: it runs once
    // per configuration and pair, and each experiment costs what its own simulation would give.
    QTemporaryDir tmp;
    const core::Mission m = shortDE();
    CountingPool pool;
    const int id = pool.addMission(m);
    core::Scenario scenario = core::RaceDesigner::scenarioFor(core::RaceDesigner::Objective::ByRank);
    scenario.maxExperiments = 500;
    scenario.nbIterations = 2;
    scenario.seed = 5;
    core::RaceDesigner race(pool, id, m, scenario, core::RaceDesigner::Objective::ByRank);
    const std::string log = tmp.path().toStdString() + "/race.jsonl";
    race.setLog(log);
    const std::vector<std::vector<double>> weights(2, std::vector<double>(80, 0.0125));
    const core::RaceDesigner::Outcome out = race.design(weights);
    QVERIFY(out.used > 100);
    QCOMPARE(out.used % 2, 0LL);
    QCOMPARE(pool.simulations, out.used / 2);
    QCOMPARE(out.simulations, out.used / 2);
    // Ten experiments, simulated alone: the same cost to the last bit.
    const std::vector<core::Experiment> experiments = core::ExperimentLog::read(log);
    QCOMPARE(static_cast<long long>(experiments.size()), out.used);
    std::map<int, std::string> switches;
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) {
        const nlohmann::json j = nlohmann::json::parse(line);
        if (j.contains("switches")) {
            switches[j["configuration"].get<int>()] = j["switches"].get<std::string>();
        }
    }
    const sim::Arena arena = m.arena();
    for (std::size_t k = 0; k < experiments.size(); k += experiments.size() / 10) {
        const core::Experiment& x = experiments[k];
        core::ControllerDescription c;
        c.first = core::parseFsmString(switches.at(x.configuration));
        const std::uint64_t seed = race.simulationSeed(x.instance, x.seed);
        const core::RunFeatures phi = core::simulateJob(m, arena, c, seed);
        const double alone =
            core::RaceDesigner::cost(core::RaceDesigner::Objective::ByRank, phi, weights, x.instance);
        QCOMPARE(std::bit_cast<std::uint64_t>(alone), std::bit_cast<std::uint64_t>(x.cost));
    }
}

void TestDesign::leadInStartsWhereItsControllerLeavesTheSwarm() {
    // A mission with a lead-in starts each run where a run of the lead-in's controller leaves the robots
    // (simulated once per seed, from a seed of its own), and hands each robot to the designed machine when
    // its camera sees blue.
    const core::Mission de = shortDE();
    const std::string first = "--nstates 1 --s0 0 --rwm0 50"; // exploration
    const std::string second = "--nstates 1 --s0 1";          // stop
    core::Mission m = de.alone(1);
    const core::Mission before = de.alone(0);
    m.leadIn = core::LeadIn{core::parseFsmString(first), before.walls, before.start, before.duration};
    // The mission file keeps it.
    const core::Mission back = core::MissionFile::parse(core::MissionFile::toJson(m).dump(), "test");
    QVERIFY(back.leadIn.has_value());
    QVERIFY(back.leadIn->machine == core::parseFsmString(first));
    QCOMPARE(back.leadIn->duration, before.duration);
    QCOMPARE(back.leadIn->walls.size(), before.walls.size());
    QCOMPARE(core::MissionFile::toJson(back).dump(), core::MissionFile::toJson(m).dump());

    core::MissionRun run(m);
    const std::uint64_t seed = 12345;
    const std::vector<sim::Pose> poses = run.leadInPoses(seed);
    QCOMPARE(run.leadInPoses(seed), poses);
    QCOMPARE(run.leadInsSimulated(), 1LL);
    {
        // The same as simulating the lead-in as a mission of its own.
        const core::Mission in = m.leadInMission();
        sim::SimulationSettings ss;
        ss.robotCount = core::Mission::kRobots;
        ss.steps = in.steps();
        ss.seed = core::MissionRun::leadInSeed(seed);
        ss.start = in.start;
        core::ControllerDescription c;
        c.first = core::parseFsmString(first);
        sim::Simulation alone(in.arena(), ss, c.factory());
        alone.run();
        QCOMPARE(alone.poses(), poses);
        // Six seconds of exploration move the swarm off its start: these are not the lead-in's start poses.
        sim::Simulation still(in.arena(), ss, c.factory());
        QVERIFY(still.poses() != poses);
    }
    // The run: the lead-in's machine, switched to the designed one; the same features through a pool.
    core::ControllerDescription designed;
    designed.first = core::parseFsmString(second);
    const core::ControllerDescription runs = run.controller(designed);
    QVERIFY(runs.switched());
    QCOMPARE(core::formatFsmString(runs.first), core::formatFsmString(core::parseFsmString(first)));
    QCOMPARE(core::formatFsmString(*runs.second), core::formatFsmString(designed.first));
    const core::RunFeatures direct = run.features(designed, seed); // from the kept poses, switched
    core::LocalSimulationPool pool(2);
    const int id = pool.addMission(m);
    const std::vector<core::RunFeatures> pooled = pool.run({{id, designed, seed}, {id, designed, seed + 1}});
    QVERIFY(pooled[0] == direct);
    QVERIFY(pooled[1] != direct);
    // A recorded run (the replay's) starts there too.
    const sim::Recording rec = core::recordRun(m, designed, seed);
    QVERIFY(!rec.frames.empty());
    for (std::size_t i = 0; i < poses.size(); ++i) {
        QCOMPARE(rec.frames[0].robots[i].x, static_cast<float>(poses[i].position.x));
        QCOMPARE(rec.frames[0].robots[i].y, static_cast<float>(poses[i].position.y));
    }
    // A designed controller that is itself switched cannot follow a lead-in.
    core::ControllerDescription both = designed;
    both.second = designed.first;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, run.controller(both));
}

void TestDesign::sequentialSecondLoopSeesTheFirstLoopsSwarm() {
    // DTF-2SO-seq is DTF-2SO with the second loop's experiments started where the first loop's best
    // controller leaves the swarm: the first loops are the same to the bit, the second ones are not, and
    // both join their bests with the switch.
    QTemporaryDir tmp;
    const core::Mission m = shortDE();
    const std::string a = tmp.path().toStdString() + "/2so", b = tmp.path().toStdString() + "/seq";
    const DesignResult ra = runIn(a, tiny(DesignMethod::TwoSo), m, 2);
    const DesignResult rb = runIn(b, tiny(DesignMethod::TwoSoSeq), m, 2);
    const auto la = iterationsOf(a), lb = iterationsOf(b);
    QCOMPARE(la.size(), lb.size());
    for (std::size_t i = 0; i < la.size(); ++i) {
        if (la[i].loop == 1) {
            QVERIFY(la[i].json() == lb[i].json() && la[i].mu == lb[i].mu && la[i].machine == lb[i].machine);
        } else if (la[i].iteration == 0) {
            // The same initial machine, judged from other starts.
            QVERIFY(la[i].machine == lb[i].machine);
            QVERIFY(la[i].mu != lb[i].mu);
        }
    }
    QVERIFY(ra.best[0].machine == rb.best[0].machine && ra.best[0].l2 == rb.best[0].l2);
    QCOMPARE(rb.method, DesignMethod::TwoSoSeq);
    QCOMPARE(rb.json()["methodLabel"].get<std::string>(), std::string("DTF-2SO-seq"));
    const core::ControllerDescription c = RunFolder(b).result().controller;
    QVERIFY(c.switched());
    QCOMPARE(fsm(*c.second), fsm(rb.best[1].machine));
}

void TestDesign::aRunGoesOnOnlyOnItsSimulatorModel() {
    QTemporaryDir tmp;
    const std::string folder = tmp.path().toStdString() + "/run";
    DemonstrationDesign::create(folder, tiny(DesignMethod::Mo), shortDE());
    nlohmann::json settings = nlohmann::json::parse(text(folder + "/settings.json"));
    QCOMPARE(settings.at("simulator_model").get<int>(), sim::kSimulatorModel);
    QCOMPARE(RunFolder(folder).simulatorModel(), sim::kSimulatorModel);
    const auto write = [&](const nlohmann::json& j) {
        dtf::base::AtomicFile::writeAll(folder + "/settings.json", j.dump(2) + "\n");
    };
    // Begun on another model: it does not go on here, and the error says which model and program began it.
    settings["simulator_model"] = sim::kSimulatorModel + 1;
    write(settings);
    try {
        DemonstrationDesign::open(folder);
        QFAIL("accepted");
    } catch (const RunFolderError& e) {
        const std::string w = e.what();
        QVERIFY2(w.find("simulator model " + std::to_string(sim::kSimulatorModel + 1)) != std::string::npos,
                 e.what());
        QVERIFY2(w.find("this program simulates model " + std::to_string(sim::kSimulatorModel)) !=
                     std::string::npos,
                 e.what());
        QVERIFY2(w.find("commit") != std::string::npos, e.what());
    }
    // Folders written before the field were all of the first model.
    settings.erase("simulator_model");
    write(settings);
    QCOMPARE(RunFolder(folder).simulatorModel(), 1);
    // A field that is not a model number is named.
    settings["simulator_model"] = "two";
    write(settings);
    try {
        (void)RunFolder(folder).simulatorModel();
        QFAIL("accepted");
    } catch (const RunFolderError& e) {
        QVERIFY2(std::string(e.what()).find("settings.json: /simulator_model") != std::string::npos,
                 e.what());
    }
}

void TestDesign::designsOfTwoSimulatorModelsArePooledWithAWarning() {
    // Two committed designs of one mission, copied; then one of them marked as of another model.
    QTemporaryDir tmp;
    const fs::path root = fs::path(tmp.path().toStdString()) / "runs";
    for (const char* method : {"mo", "2so"}) {
        fs::create_directories(root / method);
        fs::copy(fs::path(DTF_RUNS_DIR) / "EA" / method / "design-1", root / method / "design-1",
                 fs::copy_options::recursive);
    }
    const auto modelWarnings = [&] {
        int n = 0;
        const ResultsTable table = ResultsTable::fromRuns(root.string(), root.string());
        for (const std::string& w : table.warnings()) {
            n += w.find("simulator model") != std::string::npos;
        }
        return n;
    };
    QCOMPARE(ResultsTable::fromRuns(root.string(), root.string()).designs().size(), std::size_t{2});
    QCOMPARE(modelWarnings(), 0);
    const std::string settingsFile = (root / "2so" / "design-1" / "settings.json").string();
    nlohmann::json settings = nlohmann::json::parse(text(settingsFile));
    settings["simulator_model"] = 2;
    dtf::base::AtomicFile::writeAll(settingsFile, settings.dump(2) + "\n");
    const ResultsTable mixed = ResultsTable::fromRuns(root.string(), root.string());
    QCOMPARE(mixed.designs().size(), std::size_t{2});
    QCOMPARE(modelWarnings(), 1);
    bool said = false;
    for (const std::string& w : mixed.warnings()) {
        said = said || w.find("(1 of model 1, 1 of model 2)") != std::string::npos;
    }
    QVERIFY(said);
}

void TestDesign::csvNamesEachVariant() {
    // Design 1 of EA's DTF-2SO-seq, cold and warm-started (committed, copied): one mission, method and seed,
    // two variants, so two rows that the method column must tell apart.
    QTemporaryDir tmp;
    const fs::path root = fs::path(tmp.path().toStdString()) / "runs";
    const fs::path committed = fs::path(DTF_RUNS_DIR).parent_path().parent_path();
    for (const char* experiment : {"twelve-missions", "warm-start"}) {
        fs::create_directories(root / experiment);
        fs::copy(committed / experiment / "runs" / "EA" / "2so-seq" / "design-1",
                 root / experiment / "design-1", fs::copy_options::recursive);
    }
    const ResultsTable table = ResultsTable::fromRuns(root.string(), root.string());
    QCOMPARE(table.designs().size(), std::size_t{2});
    const std::string csv = table.csv();
    QVERIFY(csv.find("\nEA,2so-seq,1,final,") != std::string::npos);
    QVERIFY(csv.find("\nEA,2so-seq+warm,1,final,") != std::string::npos);
    // A header, and per design its final row and one row per apprenticeship iteration (0, the first
    // machine, to 4) of each of its two loops.
    QCOMPARE(std::count(csv.begin(), csv.end(), '\n'), std::ptrdiff_t{1 + 2 * (1 + 2 * 5)});
}

void TestDesign::sameSeedSameDesignOnOneOrTwoThreads_data() {
    QTest::addColumn<QString>("method");
    QTest::newRow("DTF-MO") << "mo";
    QTest::newRow("DTF-2SO") << "2so";
    QTest::newRow("DTF-2SO-seq") << "2so-seq";
    QTest::newRow("DTF-MO-rank") << "mo-rank";
    QTest::newRow("DTF-2SO-seq, warm start") << "2so-seq+warm";
}

void TestDesign::sameSeedSameDesignOnOneOrTwoThreads() {
    QFETCH(QString, method);
    QTemporaryDir tmp;
    const core::Mission m = shortDE();
    DesignSettings s = tiny(method);
    if (s.method == DesignMethod::MoRank) {
        s.budget.experimentsPerRace = 200; // its race tests first after 10 entries
    }
    const std::string one = tmp.path().toStdString() + "/one", two = tmp.path().toStdString() + "/two";
    const DesignResult r1 = runIn(one, s, m, 1);
    runIn(two, s, m, 2);
    QCOMPARE(text(one + "/result.json"), text(two + "/result.json"));
    QCOMPARE(text(one + "/iterations.jsonl"), text(two + "/iterations.jsonl"));
    QCOMPARE(text(one + "/controller.json"), text(two + "/controller.json"));

    // Every loop has its iterations 0..2, each learned iteration with one w per sub-mission it designs
    // for, w changing from iteration to iteration; the result is the iteration of smallest L2.
    const auto lines = iterationsOf(one);
    const int loops = designsPerSubMission(s.method) ? 2 : 1;
    QCOMPARE(static_cast<int>(lines.size()), loops * (s.budget.iterations + 1));
    QCOMPARE(static_cast<int>(r1.best.size()), loops);
    for (int loop = 1; loop <= loops; ++loop) {
        std::vector<IterationRecord> its;
        for (const auto& l : lines) {
            if (l.loop == loop) {
                its.push_back(l);
            }
        }
        QCOMPARE(static_cast<int>(its.size()), s.budget.iterations + 1);
        QVERIFY(its[0].weights.empty());
        QCOMPARE(its[1].weights.size(), std::size_t(loops == 2 ? 1 : 2));
        // Each iteration's w comes from all the mu so far: a new mu changes w unless it lies beyond the
        // margin of the w before (not a support vector), and then the margin stays too.
        if (its[1].weights == its[2].weights) {
            QVERIFY(its[2].margins == its[1].margins);
            for (std::size_t k = 0; k < its[1].weights.size(); ++k) {
                const std::size_t sub = loops == 2 ? static_cast<std::size_t>(loop - 1) : k;
                const std::vector<double> expert = demonstrationMean(m, m.subMissions[sub]);
                const std::vector<double>& w = its[1].weights[k];
                const std::vector<double>& mu = its[1].mu[k];
                double slack = 0.0;
                for (std::size_t i = 0; i < w.size(); ++i) {
                    slack += w[i] * (expert[i] - mu[i]);
                }
                QVERIFY2(slack >= its[1].margins[k] - 1e-9, method.toStdString().c_str());
            }
        }
        std::size_t best = 0;
        for (std::size_t i = 0; i < its.size(); ++i) {
            if (its[i].l2 < its[best].l2) {
                best = i;
            }
        }
        const KeptIteration& b = r1.best[static_cast<std::size_t>(loop - 1)];
        QCOMPARE(b.iteration, static_cast<int>(best));
        QVERIFY(its[best].machine && b.machine == *its[best].machine);
    }
    // The controller file holds the best machine(s), joined by the switch for DTF-2SO.
    const core::ControllerDescription c = core::ControllerDescription::load(one + "/controller.json");
    QCOMPARE(c.switched(), loops == 2);
    QCOMPARE(fsm(c.first), fsm(r1.best[0].machine));
    QCOMPARE(r1.score.distances.size(), std::size_t{2});
    QVERIFY(r1.score.l2 > 0.0);
    // The score's seeds are recorded: the design's score stream, one per run.
    QCOMPARE(static_cast<int>(r1.score.seeds.size()), s.budget.scoreRuns);
    QCOMPARE(r1.score.seeds[0], core::runSeed(r1.score.seed, 0));
    // Another seed, another design.
    s.seed = 8;
    const DesignResult r3 = runIn(tmp.path().toStdString() + "/three", s, m, 2);
    QVERIFY(r3.score.l2 != r1.score.l2);
}

void TestDesign::stoppedInSecondIterationResumesToSameResult_data() {
    QTest::addColumn<QString>("method");
    QTest::addColumn<int>("loop"); // the loop in whose second iteration the run is stopped
    QTest::newRow("DTF-2SO, first loop") << "2so" << 1;
    // The second loop's lead-in is the first loop's best controller: it must come back from the replay.
    QTest::newRow("DTF-2SO-seq, second loop") << "2so-seq" << 2;
    // A warm start's initial configurations are the elites of the race before: they too must come back.
    QTest::newRow("DTF-MO, warm start") << "mo+warm" << 1;
}

void TestDesign::stoppedInSecondIterationResumesToSameResult() {
    QFETCH(QString, method);
    QFETCH(int, loop);
    QTemporaryDir tmp;
    const core::Mission m = shortDE();
    const DesignSettings s = tiny(method);
    const std::string whole = tmp.path().toStdString() + "/whole", cut = tmp.path().toStdString() + "/cut";
    runIn(whole, s, m, 2);

    std::stop_source stop;
    {
        DemonstrationDesign d = DemonstrationDesign::create(cut, s, m);
        d.setThreads(2);
        d.setStopToken(stop.get_token());
        // Stop in the middle of the second iteration's race of the loop.
        d.onProgress([&](const DesignProgress& p) {
            if (p.loop == loop && p.iteration == 2 && p.race.used >= 10) {
                stop.request_stop();
            }
        });
        QVERIFY(!d.run());
    }
    QVERIFY(!fs::exists(cut + "/result.json"));
    // Iterations 0 and 1 of the loop, after the loops before it whole.
    const std::size_t lines = static_cast<std::size_t>((loop - 1) * (s.budget.iterations + 1) + 2);
    QCOMPARE(iterationsOf(cut).size(), lines);
    QCOMPARE(RunFolder(cut).state(), RunState::Stopped);
    QVERIFY(fs::exists(cut + "/races/loop-" + std::to_string(loop) + "-iteration-2.jsonl.checkpoint"));
    {
        DemonstrationDesign d = DemonstrationDesign::open(cut);
        d.setThreads(1);
        QVERIFY(d.run().has_value());
    }
    QCOMPARE(text(cut + "/result.json"), text(whole + "/result.json"));
    QCOMPARE(text(cut + "/iterations.jsonl"), text(whole + "/iterations.jsonl"));
    QCOMPARE(text(cut + "/cost.json"), text(whole + "/cost.json"));
    // Its time is that of both sittings.
    QCOMPARE(RunFolder(cut).timing()->sittings, 2);
    QCOMPARE(RunFolder(whole).timing()->sittings, 1);
    // A finished run resumed again changes nothing.
    DemonstrationDesign again = DemonstrationDesign::open(cut);
    QVERIFY(again.finished());
    QVERIFY(again.run()->json() == RunFolder(whole).result().json());
}

void TestDesign::manualBaselineIsTheShippedMachines() {
    QTemporaryDir tmp;
    const core::Mission m = shortDE();
    DesignSettings s = tiny(DesignMethod::Manual);
    const DesignResult r = runIn(tmp.path().toStdString() + "/manual", s, m, 2);
    const core::ControllerDescription c = manualBaseline(m, baselineFolderFor(m, shipped("DE")));
    QVERIFY(c.switched());
    QVERIFY(r.controller.json() == c.json());
    QCOMPARE(r.iterations, 0);
    QVERIFY(iterationsOf(tmp.path().toStdString() + "/manual").empty());
    // A missing machine is named.
    s.baselineFolder = tmp.path().toStdString() + "/nowhere";
    try {
        runIn(tmp.path().toStdString() + "/manual2", s, m, 1);
        QFAIL("accepted");
    } catch (const core::ControllerFileError& e) {
        QVERIFY2(std::string(e.what()).find("nowhere/D.json") != std::string::npos, e.what());
    }
    // The run that failed keeps its reason (the GUI lists it as failed, not as stopped and resumable).
    const std::string failed = tmp.path().toStdString() + "/manual2";
    QVERIFY(RunFolder(failed).failure().find("nowhere/D.json") != std::string::npos);
    QCOMPARE(RunFolder(failed).state(), RunState::Failed);
    QVERIFY(RunFolder(tmp.path().toStdString() + "/manual").failure().empty());
    QCOMPARE(RunFolder(tmp.path().toStdString() + "/manual").state(), RunState::Finished);
}

void TestDesign::manualBaselineForAMissionSavedAnywhere() {
    // A mission saved outside missions/ (no baseline/ beside it) takes the bundled machines of its labels.
    QTemporaryDir tmp;
    const std::string copy = tmp.path().toStdString() + "/elsewhere/DE.json";
    fs::create_directories(fs::path(copy).parent_path());
    const core::Mission m = shortDE();
    core::MissionFile::save(m, copy);
    QCOMPARE(baselineFolderFor(m, copy), bundledBaselineFolder());
    QCOMPARE(baselineFolderFor(m, shipped("DE")),
             (fs::path(shipped("DE")).parent_path() / "baseline").string());
    DesignSettings s = tiny(DesignMethod::Manual);
    s.missionPath = copy;
    const DesignResult r = runIn(tmp.path().toStdString() + "/run", s, m, 1);
    QVERIFY(r.controller.json() == manualBaseline(m, bundledBaselineFolder()).json());
    // A baseline/ beside the mission comes first.
    fs::create_directories(fs::path(copy).parent_path() / "baseline");
    for (const char* label : {"D", "E"}) {
        fs::copy_file(bundledBaselineFolder() + "/" + label + ".json",
                      (fs::path(copy).parent_path() / "baseline" / (std::string(label) + ".json")).string());
    }
    QCOMPARE(baselineFolderFor(m, copy), (fs::path(copy).parent_path() / "baseline").string());
    // A label nobody has a machine for: refused before anything is written, naming where it looked.
    core::Mission odd = m;
    odd.subMissions[1].label = "F";
    const std::string none = tmp.path().toStdString() + "/none";
    try {
        DemonstrationDesign::create(none, s, odd);
        QFAIL("accepted");
    } catch (const DesignSettingsError& e) {
        const std::string what = e.what();
        QVERIFY2(what.find("baseline/F.json") != std::string::npos &&
                     what.find(bundledBaselineFolder()) != std::string::npos,
                 e.what());
    }
    QVERIFY(!fs::exists(none));
}

void TestDesign::runFolderIsLockedWhileARunWorks() {
    // One process at a time: a run folder locked by someone else is refused at once, naming the holder,
    // and nothing in it changes; once the holder is gone (its lock with it) the run goes on.
    QTemporaryDir tmp;
    const core::Mission m = shortDE();
    const std::string folder = tmp.path().toStdString() + "/run";
    DemonstrationDesign::create(folder, tiny(DesignMethod::Mo), m);
    {
        const base::FolderLock holder(folder);
        QVERIFY(base::FolderLock::holder(folder).find("process " + std::to_string(::getpid())) == 0);
        DemonstrationDesign d = DemonstrationDesign::open(folder);
        try {
            d.run();
            QFAIL("accepted");
        } catch (const RunFolderError& e) {
            const std::string what = e.what();
            QVERIFY2(what.find("is in use by process " + std::to_string(::getpid())) != std::string::npos,
                     e.what());
        }
        QVERIFY(!fs::exists(folder + "/iterations.jsonl"));
        QVERIFY(RunFolder(folder).failure().empty()); // refused is not failed
        // Held by this process: running here.
        QCOMPARE(RunFolder(folder).state(), RunState::Running);
    }
    QVERIFY(base::FolderLock::holder(folder).empty());
    QCOMPARE(RunFolder(folder).state(), RunState::Stopped);
    DemonstrationDesign d = DemonstrationDesign::open(folder);
    QVERIFY(d.run().has_value());
    // The experiment folder is locked the same way.
    core::ProtocolPreset p;
    p.name = "test";
    p.missions = {"DE"};
    p.designs = 1;
    p.methods = {DesignMethod::Manual};
    const std::string out = tmp.path().toStdString() + "/experiment";
    core::ExperimentProtocol protocol(p, std::string(DTF_MISSIONS_DIR), out);
    QVERIFY(!fs::exists(out)); // checking writes nothing
    fs::create_directories(out);
    const base::FolderLock holder(out);
    QVERIFY_THROWS_EXCEPTION(RunFolderError, protocol.run());
}

void TestDesign::protocolSkipsWhatIsDoneAndWritesResults() {
    QTemporaryDir tmp;
    const std::string missions = tmp.path().toStdString() + "/missions";
    fs::create_directories(missions + "/baseline");
    core::MissionFile::save(shortDE(), missions + "/DE.json");
    for (const char* label : {"D", "E"}) {
        fs::copy_file(std::string(DTF_MISSIONS_DIR) + "/baseline/" + label + ".json",
                      missions + "/baseline/" + label + ".json");
    }
    core::ProtocolPreset p;
    p.name = "test";
    p.missions = {"DE"};
    p.designs = 2;
    p.budget = {1, 60, 1, 2, 2};
    const std::string out = tmp.path().toStdString() + "/experiment";
    core::ExperimentProtocol first(p, missions, out);
    QCOMPARE(first.entries().size(), std::size_t{6});
    int started = 0;
    first.onDesignStart([&](const auto&, int, int) { ++started; });
    QVERIFY(first.run());
    QCOMPARE(started, 6);
    const std::string json = text(out + "/results.json"), csv = text(out + "/results.csv");
    const ResultsTable r = ResultsTable::load(out + "/results.json");
    QCOMPARE(r.designs().size(), std::size_t{6});
    QCOMPARE(r.missionGroups().size(), std::size_t{1});
    QCOMPARE(r.missionGroups()[0].identity, missionIdentity(shortDE()));
    // 6 final rows, and per design iterations 0..1 (DTF-2SO: two loops; manual: none): header + 6 + 2*(2 +
    // 4).
    QCOMPARE(std::count(csv.begin(), csv.end(), '\n'), std::ptrdiff_t{1 + 6 + 2 * (2 + 4)});
    QVERIFY(csv.rfind("mission,method,design,row,loop,iteration,d1,d2,l2,t1,t2,w1_1,", 0) == 0);
    QVERIFY(csv.find("\nDE,manual,2,final,,,") != std::string::npos);
    // The table from the run folders is the one results.json holds.
    QCOMPARE(core::ExperimentProtocol::results(out).json().dump(), r.json().dump());
    const std::string table = core::ExperimentReport(r).medianTable();
    QVERIFY2(table.find("DE") != std::string::npos && table.find("( 2)") != std::string::npos, table.c_str());

    // Rerun: nothing left to do, the same results.
    core::ExperimentProtocol again(p, missions, out);
    started = 0;
    again.onDesignStart([&](const auto&, int, int) { ++started; });
    QVERIFY(again.run());
    QCOMPARE(started, 0);
    QCOMPARE(text(out + "/results.json"), json);
    QCOMPARE(text(out + "/results.csv"), csv);
    // Other settings in the same folder are refused.
    p.budget.experimentsPerRace = 80;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, core::ExperimentProtocol(p, missions, out));
}

void TestDesign::protocolSideBySideIsTheSameAsOneAtATime_data() {
    QTest::addColumn<int>("threads");
    QTest::newRow("1 thread") << 1;
    QTest::newRow("2 threads") << 2;
}

void TestDesign::protocolSideBySideIsTheSameAsOneAtATime() {
    // The designs of an experiment run side by side over one pool (several open at once) give the files
    // that one design at a time gives, byte for byte: each design's seeds and results are its own.
    QFETCH(int, threads);
    QTemporaryDir tmp;
    const std::string missions = tmp.path().toStdString() + "/missions";
    fs::create_directories(missions);
    core::MissionFile::save(shortDE(), missions + "/DE.json");
    core::ProtocolPreset p;
    p.name = "test";
    p.missions = {"DE"};
    p.designs = 1;
    p.methods = {DesignMethod::Mo, DesignMethod::TwoSo, DesignMethod::TwoSoSeq};
    p.budget = {2, 60, 1, 2, 2};
    const std::string one = tmp.path().toStdString() + "/one", many = tmp.path().toStdString() + "/many";
    core::ExperimentProtocol sequential(p, missions, one);
    sequential.setThreads(threads);
    sequential.setMaxDesigns(1);
    QVERIFY(sequential.run());
    core::ExperimentProtocol together(p, missions, many);
    together.setThreads(threads);
    std::mutex lock;
    std::set<std::string> started;
    together.onDesignStart([&](const core::ExperimentEntry& e, int, int) {
        const std::lock_guard guard(lock);
        started.insert(e.folder);
    });
    QVERIFY(together.run());
    QCOMPARE(started.size(), std::size_t{3});
    QCOMPARE(text(many + "/results.csv"), text(one + "/results.csv"));
    for (const core::ExperimentEntry& e : sequential.entries()) {
        const std::string twin = many + e.folder.substr(one.size());
        for (const char* file : {"/result.json", "/iterations.jsonl", "/controller.json", "/cost.json"}) {
            QVERIFY2(text(twin + file) == text(e.folder + file), (twin + file).c_str());
        }
    }
    // The pool was measured: its slots busy for part of the run, never more than all of it.
    const core::SlotUsage u = together.usage();
    QCOMPARE(u.slotCount, threads);
    QVERIFY(u.busyShare() > 0.0 && u.busyShare() <= 1.0);
    const DesignTiming t = *RunFolder(many + "/runs/DE/mo/design-1").timing();
    QVERIFY(t.slotSeconds > 0.0 && t.busySlotSeconds > 0.0 && t.busyShare() <= 1.0);
}

void TestDesign::medianTableNamesTheLowestAndItsSignificance() {
    // Ten designs per method on two missions. On XY DTF-2SO-seq is below DTF-2SO in every pair: the exact
    // two-sided p of 10 pairs all one way is 2 / 2^10, 0.0039 once Holm-adjusted over the two missions. On
    // YX its median is lower too, but the pairs differ by alternating signs: not significant. Six designs
    // all one way (2 / 2^6 = 0.031) would not be significant over two missions: 0.0625. The manual baseline
    // ran on XY only, so its column and comparison have a gap.
    // DTF-2SO-seq's designs are made as the program recommends them (warm-started or not), so that the
    // comparisons of the recommended method are the ones printed.
    const core::RecommendedMethod recommended = core::recommendedMethod();
    QCOMPARE(recommended.method, core::DesignMethod::TwoSoSeq);
    const std::string seq = recommended.warmStart ? "DTF-2SO-seq (warm)" : "DTF-2SO-seq";
    nlohmann::json r;
    r["designs"] = nlohmann::json::array();
    const auto add = [&](const std::string& mission, const std::string& method, int design, double l2) {
        r["designs"].push_back({{"mission", mission},
                                {"method", method},
                                {"design", design},
                                {"score", {{"l2", l2}, {"distances", {l2, 0.0}}}}});
    };
    for (int n = 1; n <= 10; ++n) {
        add("XY", "2so", n, 1.0 + 0.1 * n);
        add("XY", "2so-seq", n, 0.4 + 0.11 * n); // below by 0.6 - 0.01 n: no ties
        add("XY", "manual", n, 2.0);
        add("YX", "2so", n, 1.0);
        add("YX", "2so-seq", n, 1.0 + (n % 2 ? 0.01 * n : -0.011 * n));
    }
    // Written in today's format (the one with a warm start per design), DTF-2SO-seq's set as recommended.
    nlohmann::json today = ResultsTable::fromJson(r, "results.json").json();
    for (nlohmann::json& d : today["designs"]) {
        d["warmStart"] = d["method"] == "2so-seq" && recommended.warmStart;
    }
    const ResultsTable results = ResultsTable::fromJson(today, "results.json");
    const std::string table = core::ExperimentReport(results).medianTable();
    const auto line = [&](const std::string& start) {
        const std::size_t at = table.find("\n" + start);
        return at == std::string::npos ? std::string()
                                       : table.substr(at + 1, table.find('\n', at + 1) - at - 1);
    };
    const std::string xy = line("XY  "), yx = line("YX  ");
    QVERIFY2(xy.find(seq + " DTF-2SO") != std::string::npos, table.c_str());
    QVERIFY2(xy.find(" 0.0020 (10) 0.0039 significant") != std::string::npos, table.c_str());
    QVERIFY2(yx.find(seq + " DTF-2SO") != std::string::npos && yx.find("significant") == std::string::npos,
             table.c_str());
    QVERIFY2(table.find(seq + " below DTF-2SO: 2 of 2 missions (XY YX)") != std::string::npos, table.c_str());
    QVERIFY2(table.find("DTF-2SO below manual: 1 of 1 missions (XY)") != std::string::npos, table.c_str());
    QVERIFY2(table.find("DTF-MO below") == std::string::npos, table.c_str()); // no DTF-MO designs
    // The recommended method against each other one: the differences of XY are -0.6 + 0.01 n, their
    // Hodges-Lehmann shift -0.545, its interval [-0.570, -0.520]; significant over the two missions, and
    // lower.
    const std::size_t against = table.find(seq + " against DTF-2SO: shift");
    QVERIFY2(against != std::string::npos, table.c_str());
    const std::size_t row = table.find("\nXY ", against);
    const std::string shift = table.substr(row + 1, table.find('\n', row + 1) - row - 1);
    QVERIFY2(shift.find("-0.545   [ -0.570,  -0.520]   0.0020   0.0039 lower") != std::string::npos,
             shift.c_str());
    QVERIFY2(
        table.find("median lower on 2 of 2 missions, significantly (Holm p < 0.05) on 1 (XY); median higher "
                   "on 0, significantly on 0") != std::string::npos,
        table.c_str());
    // Both missions in one test, each ranked on its own: XY's V = 0 and YX's (its positive differences, the
    // odd designs, hold the ranks 1, 3, 5, 7 and 9) 25, against 27.5 each; the variance 2 * 10 * 11 * 21 /
    // 24 = 192.5, z = (55 - 25 - 0.5) / sqrt(192.5) = 2.126, two-sided p 0.0335. Against manual, one
    // mission only: no such test.
    const std::size_t both = table.find(
        "all 2 missions in one test (signed-rank, stratified by mission): 20 pairs, 15 lower, p 0.033 (not "
        "adjusted)\n",
        against);
    const std::size_t manual = table.find(seq + " against manual");
    QVERIFY2(both != std::string::npos && manual != std::string::npos && both < manual, table.c_str());
    QVERIFY2(table.find("missions in one test", manual) == std::string::npos, table.c_str());
    // The same as Markdown: DTF-2SO-seq's median in bold on both missions (XY: 0.4 + 0.11 * 5.5 = 1.005,
    // YX: (0.978 + 1.01) / 2 = 0.994), a gap where manual did not run; XY's shift against DTF-2SO with its
    // Holm p in bold, against manual (differences -1.6 + 0.11 n: the shift -0.995, the interval from the 9th
    // smallest to the 9th largest of the 55 Walsh averages) with its p over one mission, 2 / 2^10; the test
    // of both missions and
    // the counts of lower and higher medians.
    const std::string md = core::ExperimentReport(results).markdown();
    QVERIFY2(md.find("| XY | 1.550 | **1.005** | 2.000 |\n| YX | 1.000 | **0.994** | - |\n") !=
                 std::string::npos,
             md.c_str());
    QVERIFY2(
        md.find("| XY | -0.545 [-0.570, -0.520], **0.0039** | -0.995 [-1.270, -0.720], **0.0020** |\n") !=
            std::string::npos,
        md.c_str());
    const std::string yxShift =
        md.substr(md.rfind("| YX | "), md.find('\n', md.rfind("| YX | ")) - md.rfind("| YX | "));
    QVERIFY2(md.find("| YX | ") != md.rfind("| YX | ") && yxShift.ends_with(" | - |") &&
                 yxShift.find("**") == std::string::npos,
             md.c_str());
    QVERIFY2(md.find("| all missions | 15 of 20 pairs lower, p 0.033 | - |\n") != std::string::npos,
             md.c_str());
    QVERIFY2(md.find("| lower | 2 of 2 (1) | 1 of 1 (1) |\n| higher | 0 of 2 (0) | 0 of 1 (0) |\n") !=
                 std::string::npos,
             md.c_str());
}

void TestDesign::costIsWhatTheDesignSimulated_data() {
    QTest::addColumn<QString>("method");
    for (const char* m : {"mo", "2so", "2so-seq", "mo-rank", "manual"}) {
        QTest::newRow(m) << m;
    }
}

void TestDesign::costIsWhatTheDesignSimulated() {
    // DesignCost reads back from the folder what the design asked the simulator for, counted here as it
    // ran: the same simulations and simulated seconds, and the result's experiments.
    QFETCH(QString, method);
    QTemporaryDir tmp;
    const std::string folder = tmp.path().toStdString() + "/run";
    const core::Mission m = shortDE();
    DesignSettings s = tiny(*methodFromKey(method.toStdString()));
    s.budget.experimentsPerRace = std::max(s.budget.experimentsPerRace, s.minimumBudget());
    CountingPool pool;
    DemonstrationDesign d = DemonstrationDesign::create(folder, s, m);
    d.setPool(&pool);
    const DesignResult r = *d.run();
    const DesignCost c = *RunFolder(folder).cost();
    QCOMPARE(c.experiments, r.experiments);
    QCOMPARE(c.simulations, pool.simulations);
    QCOMPARE(c.simulatedSeconds(), pool.seconds);
    QCOMPARE(c.scoreSeconds, s.budget.scoreRuns * m.duration);
    QCOMPARE(c.leadInSeconds > 0.0, method == "2so-seq");
    // Beside the cost, what it took: wall and CPU seconds, in one sitting.
    const DesignTiming timing = *RunFolder(folder).timing();
    QVERIFY(timing.seconds > 0.0 && timing.cpuSeconds > 0.0);
    QCOMPARE(timing.sittings, 1);
    if (method == "mo-rank") { // a simulation for each pair of twin instances
        QVERIFY(static_cast<double>(c.experiments) * m.duration == 2.0 * c.raceSeconds);
    }
    // The design recorded it in cost.json, which outlives the race logs.
    fs::remove_all(folder + "/races");
    fs::remove(folder + "/iterations.jsonl");
    QCOMPARE(RunFolder(folder).cost()->json().dump(), c.json().dump());
    QVERIFY(!RunFolder(tmp.path().toStdString()).cost());
}

void TestDesign::warmStartRacesTheElitesOfTheRaceBefore() {
    // A warm-started race begins with the final elites of the race before it, as configurations 1, 2, ...
    // (the best first), at the same budget; a loop's first race has none and is the cold one to the bit.
    QTemporaryDir tmp;
    const core::Mission m = shortDE();
    const std::string cold = tmp.path().toStdString() + "/cold", warm = tmp.path().toStdString() + "/warm";
    DesignSettings s = tiny(DesignMethod::TwoSo);
    s.budget.iterations = 3;
    const DesignResult rc = runIn(cold, s, m, 2);
    s.warmStart = true;
    const DesignResult rw = runIn(warm, s, m, 2);
    QVERIFY(RunFolder(warm).settings().warmStart);
    QVERIFY(!RunFolder(cold).settings().warmStart);
    QVERIFY(text(cold + "/settings.json").find("warmStart") == std::string::npos);
    const auto lines = iterationsOf(warm);
    const auto canonical = [](const std::string& switches) {
        return core::formatFsmString(core::parseFsmString(switches));
    };
    for (int loop = 1; loop <= 2; ++loop) {
        const std::string races = "/races/loop-" + std::to_string(loop) + "-iteration-";
        QCOMPARE(text(warm + races + "1.jsonl"), text(cold + races + "1.jsonl"));
        for (int it = 2; it <= s.budget.iterations; ++it) {
            const std::string log = warm + races + std::to_string(it) + ".jsonl";
            QVERIFY(text(log) != text(cold + races + std::to_string(it) + ".jsonl"));
            // Configuration 1 is the best of the race before: the machine that iteration learned.
            const auto before = std::find_if(lines.begin(), lines.end(), [&](const IterationRecord& l) {
                return l.loop == loop && l.iteration == it - 1;
            });
            QVERIFY(before != lines.end() && before->machine);
            QCOMPARE(canonical(loggedSwitches(log, 1)), fsm(*before->machine));
            QVERIFY(static_cast<long long>(ExperimentLog::read(log).size()) <= s.budget.experimentsPerRace);
        }
    }
    QVERIFY(rw.experiments <= 2 * s.budget.experimentsPerLoop());
    QVERIFY(rc.experiments <= 2 * s.budget.experimentsPerLoop());
    // The manual baseline races nothing to start warm.
    DesignSettings manual = tiny(DesignMethod::Manual);
    manual.warmStart = true;
    QVERIFY_THROWS_EXCEPTION(DesignSettingsError, manual.check(m));
}

QTEST_GUILESS_MAIN(TestDesign)
#include "tst_design.moc"
