// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Evaluation: d1, d2 and L2 reproducible whatever the thread count; the manual baseline beats a
// random walk on every sub-mission. MissionRun: a mission's runs as every runner runs them, with and
// without a lead-in.
#include "base/ParallelFor.h"
#include "core/control/ControllerFile.h"
#include "core/control/FsmString.h"
#include "core/evaluation/Evaluation.h"
#include "core/evaluation/MissionRun.h"
#include "core/evaluation/SimulationPool.h"
#include "core/features/FeatureMap.h"
#include "core/mission/MissionFile.h"
#include "sim/control/StateMachineController.h"
#include "sim/control/SwitchedController.h"
#include "tests/ShippedMissions.h"

#include <QTest>

#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <thread>

using namespace dtf;

using dtf::test::shipped;
using dtf::test::shortDE;

namespace {

sim::StateMachine baseline(const std::string& label) {
    return core::ControllerDescription::load(std::string(DTF_MISSIONS_DIR) + "/baseline/" + label + ".json")
        .first;
}

const char* const kRandomWalk = "--nstates 1 --s0 0 --rwm0 50";

// DTF-2SO-seq's second loop on short DE: E's 6 s after a lead-in of D's 6 s, run by an exploring machine
// whose robots then stop when they see blue.
const char* const kLeadInMachine = "--nstates 1 --s0 0 --rwm0 50 --cle0 4";
const char* const kDesigned = "--nstates 1 --s0 1";

core::Mission withLeadIn() {
    const core::Mission de = shortDE();
    core::Mission m = de.alone(1);
    const core::Mission before = de.alone(0);
    m.leadIn =
        core::LeadIn{core::parseFsmString(kLeadInMachine), before.walls, before.start, before.duration};
    return m;
}

core::ControllerDescription designed() {
    core::ControllerDescription d;
    d.first = core::parseFsmString(kDesigned);
    d.modules = "chocolate";
    return d;
}

/// The features of a simulation at the mission's sub-mission ends.
core::RunFeatures featuresAtEnds(const core::Mission& m, const sim::Simulation& simulation) {
    core::RunFeatures out;
    for (const int step : m.endSteps()) {
        for (const sim::Capture& c : simulation.captures()) {
            if (c.step == step) {
                std::vector<sim::Vec2> positions;
                for (const sim::Pose& p : c.poses) {
                    positions.push_back(p.position);
                }
                out.push_back(core::FeatureMap::of(positions, m.floor));
            }
        }
    }
    return out;
}

/// The lead-in's final poses for the mission run of `seed`, simulated by hand as docs/model.md defines it:
/// the lead-in's machine on the mission's floor with the lead-in's walls, start and length, from its own
/// seed.
std::vector<sim::Pose> leadInByHand(const core::Mission& m, std::uint64_t seed) {
    core::Mission in = m;
    in.walls = m.leadIn->walls;
    sim::SimulationSettings s;
    s.robotCount = core::Mission::kRobots;
    s.steps = core::stepsOf(m.leadIn->duration);
    s.seed = core::MissionRun::leadInSeed(seed);
    s.start = m.leadIn->start;
    sim::Simulation simulation(in.arena(), s, sim::StateMachineController::factory(m.leadIn->machine));
    simulation.run();
    return simulation.poses();
}
} // namespace

class TestEvaluation : public QObject {
    Q_OBJECT

private slots:
    void runSeedsAreDistinct();
    void sameSeedSameScoreWhateverTheThreads();
    void otherSeedOtherScore();
    void scoreIsDistanceOfMeans();
    void l2AgainstHandValues();
    void baselineBeatsRandomWalk();
    void baselineFilesAreChocolate();
    void missionRunWithoutLeadIn();
    void missionRunStartsAfterTheLeadIn();
    void missionRunRefusesWhatCannotFollowTheLeadIn();
    void missionRunSimulatesOneLeadInPerSeed();
    void leadInEvaluationIsThePoolsOnAnyThreads();
    void poolSharedByCallersGivesEachItsOwnResults();
    void poolServesTheLowestRankFirst();
    void poolFailureStaysWithItsBatch();
};

void TestEvaluation::runSeedsAreDistinct() {
    std::set<std::uint64_t> seeds;
    for (std::uint64_t s = 0; s < 50; ++s) {
        for (int k = 0; k < 50; ++k) {
            seeds.insert(core::runSeed(s, k));
        }
    }
    QCOMPARE(seeds.size(), std::size_t{2500});
}

void TestEvaluation::sameSeedSameScoreWhateverTheThreads() {
    const core::Mission m = core::MissionFile::load(shipped("AB"));
    const sim::ControllerFactory c = sim::SwitchedController::factory(baseline("A"), baseline("B"));
    std::vector<core::Evaluation> results;
    for (const int threads : {1, 2, 4}) {
        core::EvaluationSettings s;
        s.runs = 6;
        s.seed = 3;
        s.threads = threads;
        results.push_back(core::evaluate(m, c, s));
    }
    for (const core::Evaluation& e : results) {
        QCOMPARE(e.subMissions.size(), std::size_t{2});
        // To the bit: QCOMPARE on doubles forgives the last digits, the claim does not.
        QCOMPARE(std::bit_cast<std::uint64_t>(e.l2), std::bit_cast<std::uint64_t>(results[0].l2));
        for (std::size_t k = 0; k < 2; ++k) {
            QCOMPARE(std::bit_cast<std::uint64_t>(e.subMissions[k].distance),
                     std::bit_cast<std::uint64_t>(results[0].subMissions[k].distance));
        }
        QVERIFY(e.runs == results[0].runs); // vector ==: each double with ==, exact
    }
    QCOMPARE(results[2].threads, 4);
    QVERIFY(results[0].l2 > 0.0);
}

void TestEvaluation::otherSeedOtherScore() {
    const core::Mission m = core::MissionFile::load(shipped("C"));
    const sim::ControllerFactory c = sim::StateMachineController::factory(core::parseFsmString(kRandomWalk));
    core::EvaluationSettings s;
    s.runs = 3;
    const double a = core::evaluate(m, c, s).l2;
    s.seed = 2;
    QVERIFY(core::evaluate(m, c, s).l2 != a);
}

void TestEvaluation::scoreIsDistanceOfMeans() {
    // d is the distance between the mean of the runs' features and the mean of the demonstrations, and
    // L2 = sqrt(d1^2 + d2^2).
    const core::Mission m = core::MissionFile::load(shipped("DE"));
    const sim::ControllerFactory c = sim::StateMachineController::factory(core::parseFsmString(kRandomWalk));
    core::EvaluationSettings s;
    s.runs = 4;
    const core::Evaluation e = core::evaluate(m, c, s);
    for (std::size_t k = 0; k < 2; ++k) {
        std::vector<double> mean(80, 0.0);
        for (const auto& run : e.runs) {
            QCOMPARE(run[k].size(), std::size_t{80});
            for (std::size_t i = 0; i < 80; ++i) {
                mean[i] += run[k][i] / 4.0;
            }
        }
        const std::vector<double> target = core::demonstrationMean(m, m.subMissions[k]);
        QVERIFY(std::abs(core::featureDistance(mean, target) - e.subMissions[k].distance) < 1e-12);
    }
    QVERIFY(std::abs(e.l2 - std::hypot(e.subMissions[0].distance, e.subMissions[1].distance)) < 1e-12);
    // One run by hand gives the same features as the evaluation's first run.
    QCOMPARE(core::simulateFeatures(m, m.arena(), c, e.seeds[0]), e.runs[0]);
}

void TestEvaluation::l2AgainstHandValues() {
    // A mission whose numbers can be worked by hand: the white disc as the only patch, the 20 robots
    // standing still (stop) on a 4 x 5 grid of 0.2 m inside it. Sub-mission A's demonstration is that grid,
    // B's the same grid at 0.1 m. Every robot is inside the disc (its patch feature 1) and has its nearest
    // peer at the grid step D, feature 10^(-2 D / sqrt 3): 0.587570377 at 0.2 m, 0.766531393 at 0.1 m. So
    // d1 = 0, d2 = sqrt(20) (0.766531393 - 0.587570377) = 0.800337996, and L2 = d2.
    const auto grid = [](double step) {
        std::vector<sim::Vec2> out;
        for (int i = 0; i < 4; ++i) {
            for (int j = 0; j < 5; ++j) {
                out.push_back({(i - 1.5) * step, (j - 2.0) * step});
            }
        }
        return out;
    };
    core::Mission m = core::Mission::paperTemplate();
    std::erase_if(m.floor, [](const sim::FloorPatch& p) { return p.name() != "white disc"; });
    QCOMPARE(m.floor.size(), std::size_t{1});
    m.name = "hand";
    m.duration = 2.0;
    std::vector<sim::Pose> start;
    for (const sim::Vec2& p : grid(0.2)) {
        start.push_back({p, 0.0});
    }
    m.start = sim::StartDistribution::fixed(start);
    m.subMissions = {{"A", "the grid", 1.0, {{grid(0.2), ""}}},
                     {"B", "a tighter grid", 2.0, {{grid(0.1), ""}}}};
    const sim::ControllerFactory stop =
        sim::StateMachineController::factory(core::parseFsmString("--nstates 1 --s0 1"));
    core::EvaluationSettings s;
    s.runs = 2;
    const core::Evaluation e = core::evaluate(m, stop, s);
    const double near = std::pow(10.0, -2.0 * 0.1 / std::sqrt(3.0)),
                 far = std::pow(10.0, -2.0 * 0.2 / std::sqrt(3.0));
    QVERIFY(std::abs(far - 0.587570377) < 1e-9 && std::abs(near - 0.766531393) < 1e-9);
    QCOMPARE(e.subMissions[0].distance, 0.0);
    QVERIFY2(std::abs(e.subMissions[1].distance - 0.800337996) < 1e-9,
             qPrintable(QString::number(e.subMissions[1].distance, 'g', 12)));
    QVERIFY2(std::abs(e.l2 - 0.800337996) < 1e-9, qPrintable(QString::number(e.l2, 'g', 12)));
}

void TestEvaluation::baselineBeatsRandomWalk() {
    // On A, B, C and E the hand-made machine beats a random walk. On D (the left black triangle) no
    // Chocolate machine can tell the left triangle from the right, so the baseline gathers about half the
    // swarm on each, which scores about as a random walk does: over 40 runs 3.80 against 3.78 (simulator
    // model 1) and 3.72 against 3.75 (model 2). There it must only not be clearly worse: by less than 0.15,
    // about twice what 10 runs' L2 moved from 40 runs' here.
    std::printf("sub-mission   d(baseline)   d(random walk)   (10 runs each, seed 1)\n");
    for (const std::string label : {"A", "B", "C", "D", "E"}) {
        const core::Mission m = core::MissionFile::load(shipped(label));
        core::EvaluationSettings s;
        s.runs = 10;
        const double base = core::evaluate(m, sim::StateMachineController::factory(baseline(label)), s).l2;
        const double walk =
            core::evaluate(m, sim::StateMachineController::factory(core::parseFsmString(kRandomWalk)), s).l2;
        std::printf("%11s   %11.3f   %14.3f\n", label.c_str(), base, walk);
        const double margin = label == "D" ? 0.15 : 0.0;
        QVERIFY2(base < walk + margin, qPrintable(QString("%1: baseline %2, random walk %3")
                                                      .arg(QString::fromStdString(label))
                                                      .arg(base)
                                                      .arg(walk)));
    }
}

void TestEvaluation::baselineFilesAreChocolate() {
    for (const char* label : {"A", "B", "C", "D", "E"}) {
        const core::ControllerDescription d =
            core::ControllerDescription::load(std::string(DTF_MISSIONS_DIR) + "/baseline/" + label + ".json");
        QCOMPARE(d.modules, std::string("chocolate"));
        QVERIFY(!d.switched());
        QVERIFY(d.first.states.size() <= 4);
        QVERIFY(!d.note.empty()); // the rationale
        for (const sim::State& st : d.first.states) {
            QCOMPARE(st.behaviour.emitted, sim::Colour::Off);
            QVERIFY(!st.behaviour.readsCamera());
            QVERIFY(static_cast<int>(st.behaviour.type) <= 5);
            for (const sim::Transition& t : st.transitions) {
                QVERIFY(static_cast<int>(t.condition.type) <= 5);
            }
        }
    }
}

void TestEvaluation::missionRunWithoutLeadIn() {
    // The mission's own start and length, its sub-missions' ends captured, the designed controller as it is.
    const core::Mission m = shortDE();
    core::MissionRun run(m);
    const sim::SimulationSettings s = run.settings(77);
    QCOMPARE(s.robotCount, 20);
    QCOMPARE(s.steps, 120);
    QCOMPARE(s.seed, std::uint64_t{77});
    QCOMPARE(s.captureSteps, (std::vector<int>{60, 120}));
    QVERIFY(!s.start.isFixed() && !s.start.isContinued() && !s.start.region());
    QCOMPARE(s.noise.proximity, sim::SimulationSettings{}.noise.proximity);
    const core::ControllerDescription c = run.controller(designed());
    QVERIFY(!c.switched());
    QVERIFY(c.first == designed().first);
    // The same run however it is asked for: as a description, as a factory, as simulateFeatures and as a
    // simulation built by hand from the settings.
    const core::RunFeatures phi = run.features(designed(), 77);
    QCOMPARE(phi.size(), std::size_t{2});
    QVERIFY(run.features(designed().factory(), 77) == phi);
    QVERIFY(core::simulateFeatures(m, m.arena(), designed().factory(), 77) == phi);
    QVERIFY(core::simulateJob(m, m.arena(), designed(), 77) == phi);
    sim::Simulation byHand(m.arena(), s, designed().factory());
    byHand.run();
    QVERIFY(featuresAtEnds(m, byHand) == phi);
    QCOMPARE(run.leadInsSimulated(), 0LL);
    QVERIFY_THROWS_EXCEPTION(std::logic_error, run.leadInPoses(77));
}

void TestEvaluation::missionRunStartsAfterTheLeadIn() {
    // Each run starts where the lead-in's machine leaves the swarm after its 6 s, and each robot runs that
    // machine until it sees blue, then the designed one: the definition, built by hand, to the bit.
    const core::Mission m = withLeadIn();
    core::MissionRun run(m);
    for (const std::uint64_t seed : {std::uint64_t{3}, std::uint64_t{0xFFFFFFFFFFFFFFFFULL}}) {
        const std::vector<sim::Pose> lead = leadInByHand(m, seed);
        QVERIFY(run.leadInPoses(seed) == lead);
        const sim::SimulationSettings s = run.settings(seed);
        QVERIFY(s.start.isContinued());
        QVERIFY(s.start.poses() == lead);
        QCOMPARE(s.steps, 60);
        QCOMPARE(s.seed, seed);
        QCOMPARE(s.captureSteps, (std::vector<int>{60}));

        sim::SimulationSettings byHand;
        byHand.robotCount = 20;
        byHand.steps = 60;
        byHand.seed = seed;
        byHand.start = sim::StartDistribution::continued(lead);
        byHand.captureSteps = {60};
        sim::Simulation simulation(
            m.arena(), byHand,
            sim::SwitchedController::factory(m.leadIn->machine, core::parseFsmString(kDesigned)));
        simulation.run();
        const core::RunFeatures phi = run.features(designed(), seed);
        QVERIFY(featuresAtEnds(m, simulation) == phi);
        QVERIFY(core::simulateJob(m, m.arena(), designed(), seed) == phi); // not kept: simulated again
        // The lead-in moved the swarm: the run does not start from the lead-in's own start.
        sim::Simulation still(m.arena(), byHand, designed().factory());
        QVERIFY(still.poses() == lead);
        QVERIFY(leadInByHand(m, seed + 1) != lead);
    }
    const core::ControllerDescription c = run.controller(designed());
    QVERIFY(c.switched());
    QVERIFY(c.first == m.leadIn->machine);
    QVERIFY(*c.second == designed().first);
    QCOMPARE(c.modules, std::string("chocolate"));
    QCOMPARE(run.leadInsSimulated(), 2LL);
}

void TestEvaluation::missionRunRefusesWhatCannotFollowTheLeadIn() {
    const core::Mission m = withLeadIn();
    core::MissionRun run(m);
    core::ControllerDescription both = designed();
    both.second = designed().first;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, run.controller(both));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, run.features(both, 1));
    // A factory cannot be switched to: refused, not run without the switch.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, run.features(designed().factory(), 1));
    core::EvaluationSettings s;
    s.runs = 2;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, core::evaluate(m, designed().factory(), s));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, core::evaluate(m, both, s));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             core::simulateFeatures(m, m.arena(), designed().factory(), 1));
    QCOMPARE(run.leadInsSimulated(), 0LL); // refused before any lead-in ran
    // A lead-in machine that is not one.
    core::Mission bad = m;
    bad.leadIn->machine.states.clear();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, core::MissionRun{bad});
}

void TestEvaluation::missionRunSimulatesOneLeadInPerSeed() {
    // 24 runs of 3 seeds on 4 threads, the seeds asked for at once: each lead-in is simulated once, and
    // every run of a seed gets the same start as a run alone.
    const core::Mission m = withLeadIn();
    core::MissionRun run(m);
    const std::vector<std::uint64_t> seeds = {11, 12, 13};
    std::vector<std::vector<sim::Pose>> starts(24);
    base::parallelFor(starts.size(), 4,
                      [&](std::size_t i) { starts[i] = run.settings(seeds[i % 3]).start.poses(); });
    QCOMPARE(run.leadInsSimulated(), 3LL);
    for (std::size_t i = 0; i < starts.size(); ++i) {
        QVERIFY(starts[i] == leadInByHand(m, seeds[i % 3]));
    }
    QVERIFY(starts[0] != starts[1]);
    (void)run.features(designed(), 12);
    QCOMPARE(run.leadInsSimulated(), 3LL);
}

void TestEvaluation::leadInEvaluationIsThePoolsOnAnyThreads() {
    // A lead-in mission scored here on 1 or 3 threads and through a pool gives the same runs, to the bit.
    const core::Mission m = withLeadIn();
    core::EvaluationSettings s;
    s.runs = 4;
    s.seed = 5;
    s.threads = 1;
    const core::Evaluation one = core::evaluate(m, designed(), s);
    s.threads = 3;
    const core::Evaluation three = core::evaluate(m, designed(), s);
    core::LocalSimulationPool pool(2);
    const int id = pool.addMission(m);
    const core::Evaluation pooled = core::evaluate(pool, id, m, designed(), s);
    QCOMPARE(one.runs.size(), std::size_t{4});
    QVERIFY(three.runs == one.runs);
    QVERIFY(pooled.runs == one.runs);
    QCOMPARE(std::bit_cast<std::uint64_t>(pooled.l2), std::bit_cast<std::uint64_t>(one.l2));
    core::MissionRun run(m);
    for (std::size_t k = 0; k < one.seeds.size(); ++k) {
        QVERIFY(run.features(designed(), one.seeds[k]) == one.runs[k]);
    }
}

namespace {
std::vector<core::SimulationJob> jobsOf(int mission, std::uint64_t firstSeed, int count) {
    std::vector<core::SimulationJob> jobs;
    for (int k = 0; k < count; ++k) {
        jobs.push_back({mission, designed(), firstSeed + static_cast<std::uint64_t>(k)});
    }
    return jobs;
}
} // namespace

void TestEvaluation::poolSharedByCallersGivesEachItsOwnResults() {
    // Two callers at once on one pool, at two ranks: each gets what its batch gives alone, in job order.
    const core::Mission m = shortDE();
    core::LocalSimulationPool alone(1);
    const int a = alone.addMission(m);
    const std::vector<core::RunFeatures> first = alone.run(jobsOf(a, 1, 6));
    const std::vector<core::RunFeatures> second = alone.run(jobsOf(a, 11, 6));
    core::LocalSimulationPool shared(2);
    const int s = shared.addMission(m);
    std::vector<core::RunFeatures> x, y;
    std::thread t([&] { x = shared.runRanked(jobsOf(s, 1, 6), 1, {}); });
    y = shared.runRanked(jobsOf(s, 11, 6), 0, {});
    t.join();
    QVERIFY(x == first);
    QVERIFY(y == second);
    QVERIFY(first != second);
    const core::SlotUsage u = shared.usage();
    QCOMPARE(u.slotCount, 2);
    QVERIFY(u.busySeconds > 0.0 && u.busySeconds <= u.slotSeconds());
    QVERIFY(shared.cpuSecondsOf(0) > 0.0 && shared.cpuSecondsOf(1) > 0.0);
    QCOMPARE(shared.cpuSecondsOf(7), 0.0);
}

void TestEvaluation::poolServesTheLowestRankFirst() {
    // One slot, a long batch of rank 5 under way, then a short one of rank 0: the short one is served as
    // soon as the slot is free, and ends long before the long one.
    core::LocalSimulationPool pool(1);
    const int id = pool.addMission(shortDE());
    std::atomic<bool> begun{false};
    std::atomic<int> order{0};
    int longEnded = 0, shortEnded = 0;
    std::thread t([&] {
        begun = true;
        pool.runRanked(jobsOf(id, 1, 200), 5, {});
        longEnded = ++order;
    });
    while (!begun) {
        std::this_thread::yield();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    pool.runRanked(jobsOf(id, 100, 2), 0, {});
    shortEnded = ++order;
    t.join();
    QCOMPARE(shortEnded, 1);
    QCOMPARE(longEnded, 2);
}

void TestEvaluation::poolFailureStaysWithItsBatch() {
    // A job that cannot run (a switched controller after a lead-in) fails its own batch, with its error;
    // another caller's batch on the same pool runs to its end.
    core::LocalSimulationPool pool(2);
    const int bad = pool.addMission(withLeadIn());
    const int good = pool.addMission(shortDE());
    core::ControllerDescription switched = designed();
    switched.second = switched.first;
    std::vector<core::SimulationJob> failing = jobsOf(bad, 1, 4);
    failing[2].controller = switched;
    std::vector<core::RunFeatures> fine;
    std::thread t([&] { fine = pool.runRanked(jobsOf(good, 1, 6), 1, {}); });
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, pool.runRanked(failing, 0, {}));
    t.join();
    QCOMPARE(fine.size(), std::size_t{6});
    for (const core::RunFeatures& f : fine) {
        QCOMPARE(f.size(), std::size_t{2});
    }
    // And the pool goes on working.
    QCOMPARE(pool.run(jobsOf(good, 1, 2)).size(), std::size_t{2});
}

QTEST_GUILESS_MAIN(TestEvaluation)
#include "tst_evaluation.moc"
