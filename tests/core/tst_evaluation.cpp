// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Evaluation (issue 4): d1, d2 and L2 reproducible whatever the thread count; the manual baseline beats a
// random walk on every sub-mission.
#include "core/control/ControllerFile.h"
#include "core/control/FsmString.h"
#include "core/evaluation/Evaluation.h"
#include "core/features/FeatureMap.h"
#include "core/mission/MissionFile.h"
#include "sim/control/StateMachineController.h"
#include "sim/control/SwitchedController.h"
#include "tests/ShippedMissions.h"

#include <QTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>

using namespace dtf;

using dtf::test::shipped;

namespace {

sim::StateMachine baseline(const std::string& label) {
    return core::ControllerDescription::load(std::string(DTF_MISSIONS_DIR) + "/baseline/" + label + ".json")
        .first;
}

const char* const kRandomWalk = "--nstates 1 --s0 0 --rwm0 50";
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
    std::printf("sub-mission   d(baseline)   d(random walk)   (10 runs each, seed 1)\n");
    for (const char* label : {"A", "B", "C", "D", "E"}) {
        const core::Mission m = core::MissionFile::load(shipped(label));
        core::EvaluationSettings s;
        s.runs = 10;
        const double base = core::evaluate(m, sim::StateMachineController::factory(baseline(label)), s).l2;
        const double walk =
            core::evaluate(m, sim::StateMachineController::factory(core::parseFsmString(kRandomWalk)), s).l2;
        std::printf("%11s   %11.3f   %14.3f\n", label, base, walk);
        QVERIFY2(base < walk,
                 qPrintable(QString("%1: baseline %2, random walk %3").arg(label).arg(base).arg(walk)));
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

QTEST_GUILESS_MAIN(TestEvaluation)
#include "tst_evaluation.moc"
