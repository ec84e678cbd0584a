// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Determinism: a fixed seed's run hashes to a stored value, on any thread and with another run at the same
// time; the random generator matches the published xoshiro256++ / splitmix64 algorithms.

#include "SimTestSupport.h"
#include "base/RandomGenerator.h"
#include "sim/Simulation.h"
#include "sim/arena/Arena.h"
#include "sim/control/RandomWalkController.h"
#include "sim/control/StateMachineController.h"

#include <QTest>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

using namespace dtf::sim;

namespace {

/// FNV-1a (64 bits) over the bit patterns of x, y and heading of every robot after every step of a
/// 1,200-step run of the default settings and the random-walk controller.
///
/// When a change to the simulator is meant to change runs, update this value from the test's output
/// ("golden hash of seed 42: ...") and say why in the commit message.
constexpr std::uint64_t kGoldenHashSeed42 = 0xf74d9443bebe8675ull;

class Fnv1a {
public:
    void add(double v) {
        auto bits = std::bit_cast<std::uint64_t>(v);
        for (int i = 0; i < 8; ++i) {
            hash_ ^= bits & 0xffu;
            hash_ *= 0x100000001b3ull;
            bits >>= 8;
        }
    }
    std::uint64_t value() const { return hash_; }

private:
    std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

/// The hash of every robot's x, y and heading after each of the simulation's next 1,200 steps.
std::uint64_t poseHash(Simulation& sim) {
    Fnv1a hash;
    for (int s = 0; s < 1200; ++s) {
        sim.step();
        for (const RobotBody& b : sim.robots()) {
            hash.add(b.position.x);
            hash.add(b.position.y);
            hash.add(b.heading);
        }
    }
    return hash.value();
}

std::uint64_t runHash(std::uint64_t seed, bool readsCamera = true) {
    SimulationSettings settings;
    settings.seed = seed;
    Simulation sim(Arena::paperHexagon(), settings, RandomWalkController::factory(20, readsCamera));
    return poseHash(sim);
}

/// The same hash for a run that exercises the contacts, which the random walk of seed 42 never does (its
/// robots turn away before touching anything): 20 robots from seed 4's start driving straight at the vertex
/// (1, 0) for 600 steps, with the reference's noise.
constexpr std::uint64_t kGoldenCrowdHash = 0x316a54b3c503e1d0ull;

std::uint64_t crowdHash() {
    const Arena arena = Arena::paperHexagon();
    dtf::base::RandomGenerator rng(4);
    std::vector<Pose> poses = StartDistribution{}.draw(arena, 20, epuck::kBodyRadius, rng);
    for (Pose& p : poses) {
        p.heading = (Vec2{1.0, 0.0} - p.position).angle();
    }
    SimulationSettings settings = dtf::test::placedRobots(poses, NoiseModel{});
    settings.seed = 4;
    Simulation sim(arena, settings, dtf::test::drive(epuck::kMaxWheelSpeed, epuck::kMaxWheelSpeed));
    Fnv1a hash;
    double closest = 1.0;
    for (int s = 0; s < 600; ++s) {
        sim.step();
        for (const RobotBody& b : sim.robots()) {
            hash.add(b.position.x);
            hash.add(b.position.y);
            hash.add(b.heading);
            closest = std::min(closest, sim.arena().signedDistanceToWalls(b.position));
        }
    }
    if (closest > epuck::kBodyRadius + 0.001) {
        return 0; // the run did not reach the walls: not the run this hash is about
    }
    return hash.value();
}

/// The same for a run whose robots act on what their cameras see (the random walk only computes it): a
/// two-state machine that follows cyan LEDs while lit magenta and flees the green corner while lit cyan,
/// switching on seeing magenta and at random. Every camera summary goes into the hash as well.
constexpr std::uint64_t kGoldenCameraHash = 0x9cd9e72fff08edd1ull;

std::uint64_t cameraRunHash() {
    StateMachine m;
    Behaviour follow;
    follow.type = BehaviourType::ColourFollowing;
    follow.velocity = 1.0;
    follow.colour = Colour::Cyan;
    follow.emitted = Colour::Magenta;
    Behaviour flee;
    flee.type = BehaviourType::ColourElusion;
    flee.velocity = 1.0;
    flee.colour = Colour::Green;
    flee.emitted = Colour::Cyan;
    Condition seeMagenta;
    seeMagenta.type = ConditionType::ColourDetection;
    seeMagenta.colour = Colour::Magenta;
    seeMagenta.probability = 0.3;
    Condition sometimes;
    sometimes.type = ConditionType::FixedProbability;
    sometimes.probability = 0.05;
    m.states.push_back({follow, {Transition{1, seeMagenta}}});
    m.states.push_back({flee, {Transition{0, sometimes}}});
    SimulationSettings settings;
    settings.seed = 42;
    Simulation sim(Arena::paperHexagon(), settings, StateMachineController::factory(m));
    Fnv1a hash;
    for (int s = 0; s < 1200; ++s) {
        sim.step();
        for (int i = 0; i < sim.robotCount(); ++i) {
            const RobotBody& b = sim.robots()[static_cast<std::size_t>(i)];
            hash.add(b.position.x);
            hash.add(b.position.y);
            hash.add(b.heading);
            for (const Colour c : {Colour::Green, Colour::Red, Colour::Cyan, Colour::Magenta}) {
                // + 0.0: a zero sum may come out as -0 or +0, which no module tells apart.
                hash.add(sim.referenceModel(i).colourBlobCount(c));
                hash.add(sim.referenceModel(i).colourVector(c).x + 0.0);
                hash.add(sim.referenceModel(i).colourVector(c).y + 0.0);
            }
        }
    }
    return hash.value();
}

/// The same for the modules of the reference's own check runs (exploration with rwm 50, attraction and
/// repulsion with alpha 3), joined by fixed-probability transitions so that every robot uses each of them:
/// the random walk above reads no message buffer and takes no exploration turn, so a change to those moves
/// only this hash.
constexpr std::uint64_t kGoldenModulesHash = 0x8968ea3db9dc00c6ull;

std::uint64_t modulesRunHash() {
    Behaviour explore;
    explore.type = BehaviourType::Exploration;
    explore.randomWalkSteps = 50;
    Behaviour attract;
    attract.type = BehaviourType::Attraction;
    attract.attraction = 3.0;
    Behaviour repel;
    repel.type = BehaviourType::Repulsion;
    repel.repulsion = 3.0;
    Condition sometimes;
    sometimes.type = ConditionType::FixedProbability;
    sometimes.probability = 0.01;
    StateMachine m;
    m.states.push_back({explore, {Transition{1, sometimes}}});
    m.states.push_back({attract, {Transition{2, sometimes}}});
    m.states.push_back({repel, {Transition{0, sometimes}}});
    SimulationSettings settings;
    settings.seed = 42;
    Simulation sim(Arena::paperHexagon(), settings, StateMachineController::factory(m));
    return poseHash(sim);
}

QString hex(std::uint64_t v) {
    return QStringLiteral("0x%1").arg(v, 16, 16, QLatin1Char('0'));
}

} // namespace

class TestDeterminism : public QObject {
    Q_OBJECT

private slots:
    void fnvOfKnownInput();
    void goldenHash();
    void twoThreadsAtOnce();
    void goldenCrowdHash();
    void goldenCameraHash();
    void goldenModulesHash();
    void otherSeedsDiffer();
    void skippingAnUnreadCameraChangesNothing();
    void runEqualsSteps();
    void capturesAtTheSubMissionEnds();
    void generatorMatchesReference();
    void generatorDistributions();
};

void TestDeterminism::fnvOfKnownInput() {
    // FNV-1a 64 of the eight bytes of 1.0 (0x3ff0000000000000, little-endian first), by hand.
    Fnv1a h;
    h.add(0.0);
    Fnv1a g;
    g.add(-0.0);
    QVERIFY(h.value() != g.value());
    std::uint64_t expected = 0xcbf29ce484222325ull;
    for (std::uint8_t byte : {0, 0, 0, 0, 0, 0, 0xf0, 0x3f}) {
        expected = (expected ^ byte) * 0x100000001b3ull;
    }
    Fnv1a one;
    one.add(1.0);
    QCOMPARE(one.value(), expected);
}

void TestDeterminism::goldenHash() {
    const std::uint64_t h = runHash(42);
    qInfo("golden hash of seed 42: %s", qPrintable(hex(h)));
    QCOMPARE(hex(h), hex(kGoldenHashSeed42));
}

void TestDeterminism::twoThreadsAtOnce() {
    std::uint64_t a = 0, b = 0;
    std::thread ta([&a] { a = runHash(42); });
    std::thread tb([&b] { b = runHash(42); });
    ta.join();
    tb.join();
    QCOMPARE(hex(a), hex(kGoldenHashSeed42));
    QCOMPARE(hex(b), hex(kGoldenHashSeed42));
}

void TestDeterminism::goldenCrowdHash() {
    const std::uint64_t h = crowdHash();
    qInfo("golden hash of the crowd run: %s", qPrintable(hex(h)));
    QVERIFY(h != 0);
    QCOMPARE(hex(h), hex(kGoldenCrowdHash));
    QCOMPARE(hex(crowdHash()), hex(h));
}

void TestDeterminism::goldenCameraHash() {
    const std::uint64_t h = cameraRunHash();
    qInfo("golden hash of the camera run: %s", qPrintable(hex(h)));
    QCOMPARE(hex(h), hex(kGoldenCameraHash));
}

void TestDeterminism::goldenModulesHash() {
    const std::uint64_t h = modulesRunHash();
    qInfo("golden hash of the modules run: %s", qPrintable(hex(h)));
    QCOMPARE(hex(h), hex(kGoldenModulesHash));
}

void TestDeterminism::otherSeedsDiffer() {
    const std::uint64_t h43 = runHash(43);
    const std::uint64_t h1 = runHash(1);
    QVERIFY(h43 != kGoldenHashSeed42);
    QVERIFY(h1 != kGoldenHashSeed42);
    QVERIFY(h1 != h43);
}

void TestDeterminism::skippingAnUnreadCameraChangesNothing() {
    // The camera has no noise: skipping it for controllers that do not read it leaves the run bit for bit
    // the same.
    QCOMPARE(runHash(42, false), kGoldenHashSeed42);
}

void TestDeterminism::runEqualsSteps() {
    SimulationSettings settings;
    settings.seed = 7;
    settings.steps = 300;
    Simulation a(Arena::paperHexagon(), settings, RandomWalkController::factory());
    Simulation b(Arena::paperHexagon(), settings, RandomWalkController::factory());
    a.run();
    for (int s = 0; s < 300; ++s) {
        b.step();
    }
    QCOMPARE(a.stepsDone(), 300);
    QCOMPARE(b.stepsDone(), 300);
    DTF_VERIFY_NEAR(a.time(), 30.0, 1e-9);
    QVERIFY(a.poses() == b.poses());
    for (int i = 0; i < a.robotCount(); ++i) {
        QCOMPARE(a.robot(i).led, b.robot(i).led);
        QCOMPARE(a.controller(i).stateIndex(), b.controller(i).stateIndex());
    }
}

void TestDeterminism::capturesAtTheSubMissionEnds() {
    SimulationSettings settings;
    settings.seed = 42;
    Simulation sim(Arena::paperHexagon(), settings, RandomWalkController::factory());
    std::vector<Pose> at600;
    for (int s = 0; s < 1200; ++s) {
        sim.step();
        if (sim.stepsDone() == 600) {
            at600 = sim.poses();
        }
    }
    QCOMPARE(sim.captures().size(), std::size_t{2});
    QCOMPARE(sim.captures()[0].step, 600);
    QCOMPARE(sim.captures()[1].step, 1200);
    QVERIFY(sim.captures()[0].poses == at600);
    QVERIFY(sim.captures()[1].poses == sim.poses());
    QVERIFY(at600 != sim.poses());
}

void TestDeterminism::generatorMatchesReference() {
    // First outputs of xoshiro256++ seeded by four splitmix64 draws, from an independent implementation of
    // the published algorithms (Blackman & Vigna).
    dtf::base::RandomGenerator g0(0);
    QCOMPARE(g0.next(), 0x53175d61490b23dfull);
    QCOMPARE(g0.next(), 0x61da6f3dc380d507ull);
    QCOMPARE(g0.next(), 0x5c0fdf91ec9a7bfcull);
    QCOMPARE(g0.next(), 0x02eebf8c3bbe5e1aull);
    dtf::base::RandomGenerator g42(42);
    QCOMPARE(g42.next(), 0xd0764d4f4476689full);
    QCOMPARE(g42.next(), 0x519e4174576f3791ull);
    // uniform() takes the top 53 bits.
    dtf::base::RandomGenerator u(42);
    QCOMPARE(u.uniform(), 0.8143051451229099);
    QCOMPARE(u.uniform(), 0.3188210400616611);
    // uniformPair() splits one draw into its high and low 32 bits.
    dtf::base::RandomGenerator p(42);
    double hi = 0.0, lo = 0.0;
    p.uniformPair(hi, lo);
    QCOMPARE(hi, double(0xd0764d4full) / 4294967296.0);
    QCOMPARE(lo, double(0x4476689full) / 4294967296.0);
    // reseed() starts over.
    g42.reseed(42);
    QCOMPARE(g42.next(), 0xd0764d4f4476689full);
}

void TestDeterminism::generatorDistributions() {
    dtf::base::RandomGenerator rng(123);
    const int n = 200000;
    int counts[7] = {};
    double sum = 0.0, sum2 = 0.0;
    int hits = 0;
    for (int k = 0; k < n; ++k) {
        const std::int64_t v = rng.uniformInt(-3, 3);
        QVERIFY(v >= -3 && v <= 3);
        ++counts[v + 3];
        const double z = rng.normal();
        sum += z;
        sum2 += z * z;
        hits += rng.bernoulli(0.15);
        const double x = rng.uniform(-0.05, 0.05);
        QVERIFY(x >= -0.05 && x < 0.05);
    }
    for (int c : counts) {
        DTF_VERIFY_NEAR(c / double(n), 1.0 / 7.0, 0.004);
    }
    DTF_VERIFY_NEAR(sum / n, 0.0, 0.01);
    DTF_VERIFY_NEAR(sum2 / n, 1.0, 0.015);
    DTF_VERIFY_NEAR(hits / double(n), 0.15, 0.004);
    int shuffled[5] = {0, 1, 2, 3, 4};
    rng.shuffle(shuffled, 5);
    int total = 0;
    for (int v : shuffled) {
        total += 1 << v;
    }
    QCOMPARE(total, 31); // a permutation
}

QTEST_GUILESS_MAIN(TestDeterminism)
#include "tst_determinism.moc"
