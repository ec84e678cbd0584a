// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The AutoMoDe modules and the PFSM: each behaviour with hand-placed robots or known RM3 inputs,
// each condition's firing frequency, the PFSM's step semantics, the switched controller, and three
// hand-written machines that must do measurably what they are for.
#include "SimTestSupport.h"
#include "sim/Simulation.h"
#include "sim/control/Behaviour.h"
#include "sim/control/Condition.h"
#include "sim/control/StateMachineController.h"
#include "sim/control/SwitchedController.h"

#include <QTest>

#include <cmath>
#include <map>
#include <vector>

using namespace dtf::sim;
using dtf::test::degrees;
using dtf::test::kPi;

namespace {

/// Known RM3 inputs for one step.
struct Inputs {
    ProximitySensor::Readings proximity{};
    GroundSensor::Readings ground{0.5, 0.5, 0.5};
    std::vector<RabPacket> packets;
    CameraSummary camera;
};

void feed(ReferenceModel3& rm3, int step, Inputs in) {
    std::vector<CameraBlob> blobs;
    rm3.update(step, in.proximity, in.ground, in.packets, in.camera, blobs);
}

/// An RM3 that has seen the same inputs for 5 steps (so its ground majority has settled).
ReferenceModel3 settled(const Inputs& in) {
    ReferenceModel3 rm3;
    for (int s = 0; s < 5; ++s) {
        feed(rm3, s, in);
    }
    return rm3;
}

Inputs withNeighbours(int n) {
    Inputs in;
    for (int i = 0; i < n; ++i) {
        in.packets.push_back({i, 20.0, Vec2{1.0, 0.0}});
    }
    return in;
}

Behaviour behaviour(BehaviourType type) {
    Behaviour b;
    b.type = type;
    return b;
}

/// One state per robot group: robot i runs machines[group(i)].
ControllerFactory perRobot(std::vector<StateMachine> machines, std::function<int(int)> group) {
    std::vector<ControllerFactory> factories;
    for (auto& m : machines) {
        factories.push_back(StateMachineController::factory(m));
    }
    return [factories, group](int i) { return factories[static_cast<std::size_t>(group(i))](i); };
}

StateMachine single(Behaviour b) {
    StateMachine m;
    m.states.push_back({b, {}});
    return m;
}

double distance(Vec2 a, Vec2 b) {
    return (a - b).length();
}

Vec2 centroid(const std::vector<Pose>& poses, int first, int last) {
    Vec2 c;
    for (int i = first; i < last; ++i) {
        c += poses[static_cast<std::size_t>(i)].position;
    }
    return c * (1.0 / (last - first));
}

double meanNearestNeighbour(const std::vector<Pose>& poses) {
    double sum = 0.0;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        double best = 1e9;
        for (std::size_t j = 0; j < poses.size(); ++j) {
            if (i != j) {
                best = std::min(best, distance(poses[i].position, poses[j].position));
            }
        }
        sum += best;
    }
    return sum / static_cast<double>(poses.size());
}

} // namespace

class TestModules : public QObject {
    Q_OBJECT

private slots:
    // Behaviours.
    void wheelMapping_data();
    void wheelMapping();
    void explorationTurnsAwayFromObstacleOnItsRight();
    void explorationTurnStepsWithinRange();
    void explorationTurnsAwayFromWallInSimulation();
    void stopStops();
    void vectorBehavioursFollowTheirFormulas_data();
    void vectorBehavioursFollowTheirFormulas();
    void attractionApproachesGroup();
    void repulsionLeavesGroup();
    void colourFollowingHeadsForGreen();
    void colourFollowingSeeingNothingGoesStraight();
    void colourElusionFleesGreen();
    void ledColourShown();
    void phototaxisWithoutLightGoesStraight();

    // Conditions.
    void conditionFrequencies_data();
    void conditionFrequencies();

    // The PFSM.
    void everyStateLastsAtLeastTwoSteps();
    void transitionsTriedInRandomOrder();
    void destinationIndexSkipsOrigin();
    void cameraReadOnlyWhenNeeded();
    void switchOnBlueIsForGood();
    void invalidMachineRefused();

    // Machines that do what they are for.
    void aggregationOnWhiteDisc();
    void rightTriangleFollowingGreen();
    void repulsionSpreadsOut();
};

// --- Behaviours ------------------------------------------------------------------------------------------

void TestModules::wheelMapping_data() {
    QTest::addColumn<double>("angle");
    QTest::addColumn<double>("left");
    QTest::addColumn<double>("right");
    const double v = epuck::kMaxWheelSpeed;
    QTest::newRow("ahead") << 0.0 << v << v;
    QTest::newRow("60 degrees left") << degrees(60) << v * 0.5 << v;
    QTest::newRow("60 degrees right") << degrees(-60) << v << v * 0.5;
    QTest::newRow("90 degrees left: pivot on the left wheel") << degrees(90) << 0.0 << v;
    QTest::newRow("behind: spin") << kPi << v << -v;
    QTest::newRow("135 degrees left") << degrees(135) << -v << v * std::sqrt(2.0);
}

void TestModules::wheelMapping() {
    QFETCH(double, angle);
    QFETCH(double, left);
    QFETCH(double, right);
    Actuation a;
    wheelsTowards(Vec2::polar(2.0, angle), a);
    // The faster wheel runs at 12 cm/s whatever the length of the vector.
    const double scale = epuck::kMaxWheelSpeed / std::max(std::abs(left), std::abs(right));
    DTF_VERIFY_NEAR(a.leftWheel, left * scale, 1e-12);
    DTF_VERIFY_NEAR(a.rightWheel, right * scale, 1e-12);
    wheelsTowards({}, a);
    QCOMPARE(a.leftWheel, 0.0);
    QCOMPARE(a.rightWheel, 0.0);
}

void TestModules::explorationTurnsAwayFromObstacleOnItsRight() {
    Behaviour b = behaviour(BehaviourType::Exploration);
    b.randomWalkSteps = 10;
    BehaviourRunner runner(b);
    dtf::base::RandomGenerator rng(3);
    runner.reset();
    Inputs clear;
    ReferenceModel3 free = settled(clear);
    Actuation a;
    runner.step(free, rng, a);
    QCOMPARE(a.leftWheel, epuck::kMaxWheelSpeed); // nothing ahead: straight
    QCOMPARE(a.rightWheel, epuck::kMaxWheelSpeed);
    Inputs wall; // sensors at -50 and -17 degrees (indices 6, 7) see a wall on the right-front
    wall.proximity[6] = 0.6;
    wall.proximity[7] = 0.8;
    const ReferenceModel3 rm3 = settled(wall);
    QVERIFY(rm3.proximityVector().y < 0.0);
    runner.step(rm3, rng, a); // sees it: this step still straight, then turns
    QCOMPARE(a.leftWheel, epuck::kMaxWheelSpeed);
    runner.step(rm3, rng, a);
    QCOMPARE(a.leftWheel, -epuck::kMaxWheelSpeed); // spins to the left, away from the wall
    QCOMPARE(a.rightWheel, epuck::kMaxWheelSpeed);
}

void TestModules::explorationTurnStepsWithinRange() {
    // Over many encounters the spin lasts between 1 and rwm steps (a draw of 0 or 1 spins once), and
    // every length in that range occurs.
    constexpr int rwm = 8;
    Behaviour b = behaviour(BehaviourType::Exploration);
    b.randomWalkSteps = rwm;
    Inputs wall;
    wall.proximity[0] = 0.9; // +17 degrees: obstacle on the left, spin right
    const ReferenceModel3 blocked = settled(wall);
    const ReferenceModel3 free = settled(Inputs{});
    dtf::base::RandomGenerator rng(11);
    std::map<int, int> lengths;
    for (int trial = 0; trial < 2000; ++trial) {
        BehaviourRunner runner(b);
        runner.reset();
        Actuation a;
        runner.step(blocked, rng, a); // triggers the turn
        int spins = 0;
        for (int s = 0; s < 200; ++s) {
            runner.step(free, rng, a);
            if (a.leftWheel == a.rightWheel) {
                break;
            }
            QCOMPARE(a.leftWheel, epuck::kMaxWheelSpeed); // right turn: left wheel forward
            QCOMPARE(a.rightWheel, -epuck::kMaxWheelSpeed);
            ++spins;
        }
        QVERIFY2(spins >= 1 && spins <= rwm, qPrintable(QString("spun %1 steps").arg(spins)));
        ++lengths[spins];
    }
    QCOMPARE(static_cast<int>(lengths.size()), rwm);
    // Draws of 0 and 1 both spin once: that length is twice as frequent as the others.
    DTF_VERIFY_NEAR(lengths[1] / 2000.0, 2.0 / (rwm + 1), 0.03);
    DTF_VERIFY_NEAR(lengths[rwm] / 2000.0, 1.0 / (rwm + 1), 0.03);
}

void TestModules::explorationTurnsAwayFromWallInSimulation() {
    // A robot driving along +x, 4 cm from the bottom wall (y = -0.866) and angled 30 degrees towards it:
    // the wall is on its right; exploration must turn it left (heading increases) and keep it off the wall.
    Behaviour b = behaviour(BehaviourType::Exploration);
    b.randomWalkSteps = 20;
    const double y = -dtf::test::kHalfSqrt3 + epuck::kBodyRadius + 0.04;
    Simulation sim(Arena::paperHexagon(), dtf::test::placedRobots({{{0.0, y}, degrees(-30)}}),
                   StateMachineController::factory(single(b)));
    double minHeading = 1e9, maxHeading = -1e9;
    for (int s = 0; s < 30; ++s) {
        sim.step();
        const Pose p = sim.poses()[0];
        minHeading = std::min(minHeading, p.heading);
        maxHeading = std::max(maxHeading, p.heading);
        QVERIFY(p.position.y > -dtf::test::kHalfSqrt3 + epuck::kBodyRadius - 0.001);
    }
    QVERIFY2(maxHeading > degrees(0), qPrintable(QString("heading reached %1 rad").arg(maxHeading)));
}

void TestModules::stopStops() {
    Behaviour b = behaviour(BehaviourType::Stop);
    b.emitted = Colour::Magenta;
    Simulation sim(Arena::paperHexagon(), dtf::test::placedRobots({{{0.1, 0.2}, 1.0}}, NoiseModel{}),
                   StateMachineController::factory(single(b)));
    for (int s = 0; s < 50; ++s) {
        sim.step();
    }
    const Pose p = sim.poses()[0];
    DTF_VERIFY_NEAR(p.position.x, 0.1, 1e-6);
    DTF_VERIFY_NEAR(p.position.y, 0.2, 1e-6);
    QCOMPARE(sim.appliedWheelSpeeds()[0], 0.0);
    QCOMPARE(sim.robots()[0].led, Colour::Magenta);
}

namespace {
/// Robots 1-5 stand in a cluster at (0.3, 0); robot 0 starts at (0, 0) facing up and runs `b`. Returns
/// its distance to the cluster's centre after 15 s, averaged over 10 seeds (reference noise).
double distanceToGroupAfter(Behaviour b) {
    StateMachine stop = single(behaviour(BehaviourType::Stop));
    double sum = 0.0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        std::vector<Pose> poses = {{{0.0, 0.0}, kPi / 2}};
        for (int k = 0; k < 5; ++k) {
            poses.push_back({Vec2{0.3, 0.0} + Vec2::polar(k == 0 ? 0.0 : 0.08, k * kPi / 2), 0.0});
        }
        SimulationSettings s = dtf::test::placedRobots(poses, NoiseModel{});
        s.seed = seed;
        Simulation sim(Arena::paperHexagon(), s,
                       perRobot({single(b), stop}, [](int i) { return i == 0 ? 0 : 1; }));
        for (int step = 0; step < 150; ++step) {
            sim.step();
        }
        const auto p = sim.poses();
        sum += distance(p[0].position, centroid(p, 1, 6));
    }
    return sum / 10.0;
}
} // namespace

void TestModules::vectorBehavioursFollowTheirFormulas_data() {
    // Fixed RM3 inputs and the wheel speeds worked by hand from the reference's formulas (docs/model.md,
    // "Behaviours"): attraction a - 6 prox with a = alpha sum(u / (1 + r_cm)); repulsion -alpha^2 sum(...)
    // - 5 prox (the reference multiplies by alpha twice); a vector shorter than 0.1 means straight ahead;
    // then the wheels: angle theta in [0, 2 pi), the inner wheel cos(theta), scaled to 12 cm/s. One
    // neighbour 10 cm away in direction (0.6, 0.8) (weight 1/11) and, where set, an obstacle on the left
    // (the 90-degree sensor reading 0.5).
    QTest::addColumn<int>("type");
    QTest::addColumn<double>("alpha");
    QTest::addColumn<bool>("obstacle");
    QTest::addColumn<double>("left");
    QTest::addColumn<double>("right");
    // a = 5/11 (0.6, 0.8): theta = 53.13 degrees, on the left: left wheel cos(53.13) = 0.6 of full speed.
    QTest::newRow("attraction") << int(BehaviourType::Attraction) << 5.0 << false << 0.072 << 0.12;
    // |a| = 0.9/11 = 0.082 < 0.1: straight ahead.
    QTest::newRow("attraction too weak: straight")
        << int(BehaviourType::Attraction) << 0.9 << false << 0.12 << 0.12;
    // a - 6 (0, 0.5) = (0.27273, -2.63636): theta = 275.906 degrees, right wheel cos = 0.102899.
    QTest::newRow("attraction and an obstacle on the left")
        << int(BehaviourType::Attraction) << 5.0 << true << 0.12 << 0.0123479;
    // -1.08^2/11 (0.6, 0.8): |.| = 0.10604, so it turns (with alpha once, 0.0982: straight); theta = 233.13
    // degrees, right wheel cos = -0.6.
    QTest::newRow("repulsion's double alpha")
        << int(BehaviourType::Repulsion) << 1.08 << false << 0.12 << -0.072;
    // -4/11 (0.6, 0.8) - 5 (0, 0.5) = (-0.21818, -2.79091): theta = 265.530 degrees, right wheel cos =
    // -0.077938.
    QTest::newRow("repulsion and an obstacle on the left")
        << int(BehaviourType::Repulsion) << 2.0 << true << 0.12 << -0.0093526;
}

void TestModules::vectorBehavioursFollowTheirFormulas() {
    QFETCH(int, type);
    QFETCH(double, alpha);
    QFETCH(bool, obstacle);
    QFETCH(double, left);
    QFETCH(double, right);
    Inputs in;
    in.packets.push_back({1, 10.0, Vec2{0.6, 0.8}});
    if (obstacle) {
        DTF_VERIFY_NEAR(ProximitySensor::angles()[2], kPi / 2.0, 1e-15);
        in.proximity[2] = 0.5;
    }
    ReferenceModel3 rm3;
    feed(rm3, 0, in);
    DTF_VERIFY_NEAR(rm3.proximityVector().y, obstacle ? 0.5 : 0.0, 1e-12);
    DTF_VERIFY_NEAR(rm3.neighbourAttraction().x, 0.6 / 11.0, 1e-12);
    DTF_VERIFY_NEAR(rm3.neighbourAttraction().y, 0.8 / 11.0, 1e-12);
    Behaviour b = behaviour(static_cast<BehaviourType>(type));
    b.attraction = b.repulsion = alpha;
    BehaviourRunner runner(b);
    dtf::base::RandomGenerator rng(1);
    Actuation out;
    runner.step(rm3, rng, out);
    DTF_VERIFY_NEAR(out.leftWheel, left, 1e-6);
    DTF_VERIFY_NEAR(out.rightWheel, right, 1e-6);
}

void TestModules::attractionApproachesGroup() {
    Behaviour b = behaviour(BehaviourType::Attraction);
    b.attraction = 5.0;
    const double d = distanceToGroupAfter(b);
    qInfo("attraction: %.3f m from the group after 15 s (started 0.30)", d);
    QVERIFY2(d < 0.16, qPrintable(QString("mean distance to the group %1 m, started at 0.30").arg(d)));
}

void TestModules::repulsionLeavesGroup() {
    Behaviour b = behaviour(BehaviourType::Repulsion);
    b.repulsion = 5.0;
    const double d = distanceToGroupAfter(b);
    qInfo("repulsion: %.3f m from the group after 15 s (started 0.30)", d);
    QVERIFY2(d > 0.5, qPrintable(QString("mean distance to the group %1 m, started at 0.30").arg(d)));
}

namespace {
/// A robot at `start` runs `b` for 10 s; its distance to the green corner (1, 0) at the end.
double distanceToGreenCornerAfter(Behaviour b, Pose start, int steps = 100) {
    Simulation sim(Arena::paperHexagon(), dtf::test::placedRobots({start}),
                   StateMachineController::factory(single(b)));
    for (int s = 0; s < steps; ++s) {
        sim.step();
    }
    return distance(sim.poses()[0].position, {1.0, 0.0});
}
} // namespace

void TestModules::colourFollowingHeadsForGreen() {
    Behaviour b = behaviour(BehaviourType::ColourFollowing);
    b.velocity = 1.0;
    b.colour = Colour::Green;
    // 0.3 m from the corner, facing away from it: it turns round and goes into the corner.
    const double d = distanceToGreenCornerAfter(b, {{0.7, 0.0}, kPi});
    qInfo("color-following: %.3f m from the green corner after 10 s (started 0.30)", d);
    QVERIFY2(d < 0.12, qPrintable(QString("ended %1 m from the green corner").arg(d)));
    // Following red instead (no red in range at first: straight on, away from the corner).
    b.colour = Colour::Red;
    QVERIFY(distanceToGreenCornerAfter(b, {{0.7, 0.0}, kPi}, 10) > 0.35);
}

void TestModules::colourFollowingSeeingNothingGoesStraight() {
    // Nothing of the colour seen: the sum of blob vectors is zero, and turned into the robot's frame it can
    // be (-0, 0), whose atan2 is pi (backwards), not 0 (straight ahead, as the reference goes).
    for (const double x : {0.0, -0.0}) {
        for (const double y : {0.0, -0.0}) {
            Inputs in;
            in.camera.vector[static_cast<std::size_t>(Colour::Green)] = Vec2{x, y};
            const ReferenceModel3 rm3 = settled(in);
            Behaviour b = behaviour(BehaviourType::ColourFollowing);
            b.velocity = 1.0;
            b.colour = Colour::Green;
            BehaviourRunner runner(b);
            dtf::base::RandomGenerator rng(1);
            Actuation a;
            runner.step(rm3, rng, a);
            QVERIFY2(a.leftWheel > 0.0 && a.leftWheel == a.rightWheel,
                     qPrintable(QString("vector (%1, %2): wheels %3, %4")
                                    .arg(x)
                                    .arg(y)
                                    .arg(a.leftWheel)
                                    .arg(a.rightWheel)));
        }
    }
}

void TestModules::colourElusionFleesGreen() {
    Behaviour b = behaviour(BehaviourType::ColourElusion);
    b.velocity = 1.0;
    b.colour = Colour::Green;
    // 0.25 m from the corner, facing it: it turns away and leaves.
    const double d = distanceToGreenCornerAfter(b, {{0.75, 0.0}, 0.0}, 50);
    qInfo("color-elusion: %.3f m from the green corner after 5 s (started 0.25)", d);
    QVERIFY2(d > 0.5, qPrintable(QString("ended %1 m from the green corner").arg(d)));
}

void TestModules::ledColourShown() {
    for (const Colour c : {Colour::Off, Colour::Yellow, Colour::Magenta, Colour::Cyan}) {
        Behaviour b = behaviour(BehaviourType::Exploration);
        b.randomWalkSteps = 5;
        b.emitted = c;
        BehaviourRunner runner(b);
        dtf::base::RandomGenerator rng(1);
        Actuation a;
        runner.step(settled(Inputs{}), rng, a);
        QCOMPARE(a.led, c);
    }
}

void TestModules::phototaxisWithoutLightGoesStraight() {
    for (const BehaviourType t : {BehaviourType::Phototaxis, BehaviourType::AntiPhototaxis}) {
        BehaviourRunner runner(behaviour(t));
        dtf::base::RandomGenerator rng(1);
        Actuation a;
        runner.step(settled(Inputs{}), rng, a);
        QCOMPARE(a.leftWheel, epuck::kMaxWheelSpeed);
        QCOMPARE(a.rightWheel, epuck::kMaxWheelSpeed);
        Inputs wall;
        wall.proximity[0] = wall.proximity[7] = 0.9; // straight ahead: turns away
        runner.step(settled(wall), rng, a);
        QVERIFY(a.leftWheel != a.rightWheel);
    }
}

// --- Conditions ------------------------------------------------------------------------------------------

void TestModules::conditionFrequencies_data() {
    QTest::addColumn<int>("type");
    QTest::addColumn<double>("p");
    QTest::addColumn<int>("xi");
    QTest::addColumn<double>("eta");
    QTest::addColumn<int>("colour");
    QTest::addColumn<double>("ground"); // every ground sensor's reading
    QTest::addColumn<int>("neighbours");
    QTest::addColumn<int>("seen"); // colour the camera sees (0: none)
    QTest::addColumn<double>("expected");
    const auto logistic = [](int n, int xi, double eta) { return 1.0 / (1.0 + std::exp(eta * (xi - n))); };
    QTest::newRow("black floor on black") << 0 << 0.7 << 0 << 0.0 << 0 << 0.0 << 0 << 0 << 0.7;
    QTest::newRow("black floor on gray") << 0 << 0.7 << 0 << 0.0 << 0 << 0.5 << 0 << 0 << 0.0;
    QTest::newRow("gray floor on gray") << 1 << 0.35 << 0 << 0.0 << 0 << 0.5 << 0 << 0 << 0.35;
    QTest::newRow("gray floor on white") << 1 << 0.35 << 0 << 0.0 << 0 << 1.0 << 0 << 0 << 0.0;
    QTest::newRow("white floor on white") << 2 << 0.9 << 0 << 0.0 << 0 << 1.0 << 0 << 0 << 0.9;
    QTest::newRow("white floor on black") << 2 << 0.9 << 0 << 0.0 << 0 << 0.0 << 0 << 0 << 0.0;
    QTest::newRow("fixed probability") << 5 << 0.25 << 0 << 0.0 << 0 << 0.5 << 0 << 0 << 0.25;
    for (const int n : {0, 2, 3, 4, 6}) {
        QTest::newRow(qPrintable(QString("neighbor count, n = %1").arg(n)))
            << 3 << 0.0 << 3 << 1.5 << 0 << 0.5 << n << 0 << logistic(n, 3, 1.5);
        QTest::newRow(qPrintable(QString("inverted neighbor count, n = %1").arg(n)))
            << 4 << 0.0 << 3 << 1.5 << 0 << 0.5 << n << 0 << 1.0 - logistic(n, 3, 1.5);
    }
    QTest::newRow("color detection, seen") << 7 << 0.6 << 0 << 0.0 << 2 << 0.5 << 0 << 2 << 0.6;
    QTest::newRow("color detection, other colour") << 7 << 0.6 << 0 << 0.0 << 2 << 0.5 << 0 << 3 << 0.0;
}

void TestModules::conditionFrequencies() {
    QFETCH(int, type);
    QFETCH(double, p);
    QFETCH(int, xi);
    QFETCH(double, eta);
    QFETCH(int, colour);
    QFETCH(double, ground);
    QFETCH(int, neighbours);
    QFETCH(int, seen);
    QFETCH(double, expected);
    Condition c;
    c.type = *conditionTypeFromId(type);
    c.probability = p;
    c.threshold = xi;
    c.steepness = eta;
    c.colour = static_cast<Colour>(colour);
    Inputs in = withNeighbours(neighbours);
    in.ground = {ground, ground, ground};
    if (seen != 0) {
        in.camera.count[static_cast<std::size_t>(seen)] = 2;
        in.camera.vector[static_cast<std::size_t>(seen)] = {0.02, 0.0};
    }
    const ReferenceModel3 rm3 = settled(in);
    QCOMPARE(rm3.neighbourCount(), neighbours);
    DTF_VERIFY_NEAR(c.chance(rm3), expected, 1e-12);
    dtf::base::RandomGenerator rng(static_cast<std::uint64_t>(1000 + type));
    constexpr int trials = 10000;
    int fired = 0;
    for (int i = 0; i < trials; ++i) {
        fired += c.holds(rm3, rng);
    }
    DTF_VERIFY_NEAR(fired / static_cast<double>(trials), expected, 0.02);
}

// --- The PFSM --------------------------------------------------------------------------------------------

namespace {
Transition always(int destination) {
    Transition t;
    t.destination = destination;
    t.condition.type = ConditionType::FixedProbability;
    t.condition.probability = 1.0;
    return t;
}
} // namespace

void TestModules::everyStateLastsAtLeastTwoSteps() {
    // Transitions that always hold: each state lasts exactly two steps (entry, then one test).
    StateMachine m;
    m.states.push_back({behaviour(BehaviourType::Stop), {always(1)}});
    m.states.push_back({behaviour(BehaviourType::Stop), {always(0)}});
    StateMachineController c(std::make_shared<const StateMachine>(m));
    c.reset();
    dtf::base::RandomGenerator rng(5);
    const ReferenceModel3 rm3 = settled(Inputs{});
    std::vector<int> states;
    for (int s = 0; s < 8; ++s) {
        states.push_back(c.stateIndex());
        Actuation a;
        c.step(rm3, rng, a);
    }
    QCOMPARE(states, (std::vector<int>{0, 0, 1, 1, 0, 0, 1, 1}));

    // Machines with probabilistic transitions: no visit to a state is shorter than two steps.
    StateMachine p = m;
    p.states[0].transitions[0].condition.probability = 0.5;
    p.states[1].transitions[0].condition.probability = 0.9;
    StateMachineController d(std::make_shared<const StateMachine>(p));
    d.reset();
    int run = 0, previous = 0, shortest = 1000, visits = 0;
    for (int s = 0; s < 5000; ++s) {
        Actuation a;
        d.step(rm3, rng, a);
        const int now = d.stateIndex();
        ++run;
        if (now != previous) {
            shortest = std::min(shortest, run);
            run = 0;
            ++visits;
        }
        previous = now;
    }
    QVERIFY(visits > 1000);
    QCOMPARE(shortest, 2);
}

void TestModules::transitionsTriedInRandomOrder() {
    // Two transitions that always hold, to states 1 and 2: the one tried first wins, half the time each.
    StateMachine m;
    m.states.push_back({behaviour(BehaviourType::Stop), {always(1), always(2)}});
    m.states.push_back({behaviour(BehaviourType::Stop), {always(0)}});
    m.states.push_back({behaviour(BehaviourType::Stop), {always(0)}});
    auto shared = std::make_shared<const StateMachine>(m);
    dtf::base::RandomGenerator rng(9);
    const ReferenceModel3 rm3 = settled(Inputs{});
    int toOne = 0;
    constexpr int trials = 10000;
    for (int t = 0; t < trials; ++t) {
        StateMachineController c(shared);
        Actuation a;
        c.step(rm3, rng, a); // entry
        c.step(rm3, rng, a); // test
        QVERIFY(c.stateIndex() == 1 || c.stateIndex() == 2);
        toOne += c.stateIndex() == 1;
    }
    DTF_VERIFY_NEAR(toOne / static_cast<double>(trials), 0.5, 0.02);
}

void TestModules::destinationIndexSkipsOrigin() {
    QCOMPARE(destinationFromIndex(1, 0), 0);
    QCOMPARE(destinationFromIndex(1, 1), 2);
    QCOMPARE(destinationFromIndex(0, 0), 1);
    QCOMPARE(destinationFromIndex(3, 2), 2);
    for (int origin = 0; origin < 4; ++origin) {
        for (int d = 0; d < 4; ++d) {
            if (d != origin) {
                QCOMPARE(destinationFromIndex(origin, destinationIndex(origin, d)), d);
            }
        }
    }
    // A machine whose state 1 goes to "index 1" lands in state 2.
    StateMachine m;
    m.states.push_back({behaviour(BehaviourType::Stop), {always(1)}});
    m.states.push_back({behaviour(BehaviourType::Stop), {always(destinationFromIndex(1, 1))}});
    m.states.push_back({behaviour(BehaviourType::Stop), {always(0)}});
    StateMachineController c(std::make_shared<const StateMachine>(m));
    dtf::base::RandomGenerator rng(1);
    const ReferenceModel3 rm3 = settled(Inputs{});
    Actuation a;
    for (int s = 0; s < 4; ++s) {
        c.step(rm3, rng, a);
    }
    QCOMPARE(c.stateIndex(), 2);
}

void TestModules::cameraReadOnlyWhenNeeded() {
    // State 0: exploration with a colour-detection transition; state 1: stop with a fixed one.
    StateMachine m;
    Behaviour e = behaviour(BehaviourType::Exploration);
    e.randomWalkSteps = 5;
    Transition seeGreen;
    seeGreen.destination = 1;
    seeGreen.condition.type = ConditionType::ColourDetection;
    seeGreen.condition.colour = Colour::Green;
    seeGreen.condition.probability = 1.0;
    m.states.push_back({e, {seeGreen}});
    m.states.push_back({behaviour(BehaviourType::Stop), {always(0)}});
    StateMachineController c(std::make_shared<const StateMachine>(m));
    QVERIFY(!c.readsCameraNextStep()); // entry step of state 0: no condition tested
    Inputs green;
    green.camera.count[static_cast<std::size_t>(Colour::Green)] = 1;
    const ReferenceModel3 rm3 = settled(green);
    dtf::base::RandomGenerator rng(1);
    Actuation a;
    c.step(rm3, rng, a);
    QVERIFY(c.readsCameraNextStep()); // now the detection will be tested
    c.step(rm3, rng, a);
    QCOMPARE(c.stateIndex(), 1);
    QVERIFY(!c.readsCameraNextStep()); // stop with a fixed probability: no camera
}

void TestModules::switchOnBlueIsForGood() {
    StateMachine first = single(behaviour(BehaviourType::Stop));
    Behaviour go = behaviour(BehaviourType::Exploration);
    go.randomWalkSteps = 5;
    go.emitted = Colour::Cyan;
    StateMachine second = single(go);
    SwitchedController c(std::make_shared<const StateMachine>(first),
                         std::make_shared<const StateMachine>(second));
    c.reset();
    dtf::base::RandomGenerator rng(1);
    const ReferenceModel3 red = settled(Inputs{});
    Inputs blueSeen;
    blueSeen.camera.count[static_cast<std::size_t>(Colour::Blue)] = 2;
    const ReferenceModel3 blue = settled(blueSeen);
    Actuation a;
    for (int s = 0; s < 5; ++s) {
        QVERIFY(c.readsCameraNextStep()); // it watches for blue
        c.step(red, rng, a);
        QCOMPARE(a.leftWheel, 0.0);
        QVERIFY(!c.switched());
    }
    c.step(blue, rng, a);
    QVERIFY(c.switched());
    QCOMPARE(a.leftWheel, epuck::kMaxWheelSpeed); // the second machine acts on that very step
    QCOMPARE(c.stateIndex(), SwitchedController::kSecondStateOffset);
    for (int s = 0; s < 5; ++s) {
        c.step(red, rng, a); // blue gone: still the second machine
        QVERIFY(c.switched());
        QCOMPARE(a.led, Colour::Cyan);
    }
    QVERIFY(!c.readsCameraNextStep()); // exploration does not read the camera
    c.reset();
    QVERIFY(!c.switched());
}

void TestModules::invalidMachineRefused() {
    StateMachine m;
    QVERIFY(!m.problem().empty()); // no states
    m.states.push_back({behaviour(BehaviourType::Stop), {always(0)}});
    QVERIFY(!m.problem().empty()); // one state with a transition
    m.states[0].transitions.clear();
    QVERIFY(m.problem().empty());
    m.states.push_back({behaviour(BehaviourType::Stop), {always(1)}});
    m.states[0].transitions.push_back(always(1));
    QVERIFY2(m.problem().find("state 1, transition 0") != std::string::npos, m.problem().c_str());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, StateMachineController::factory(m));
}

// --- Machines that work ----------------------------------------------------------------------------------

namespace {
/// The mean over 10 seeds (uniform starts, reference noise) of what `measure` says of the poses after
/// `steps` steps of machine m on every robot.
template <typename Measure>
double meanOverSeeds(const StateMachine& m, int steps, Measure measure) {
    double sum = 0.0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        SimulationSettings s;
        s.seed = seed;
        s.steps = steps;
        Simulation sim(Arena::paperHexagon(), s, StateMachineController::factory(m));
        sim.run();
        sum += measure(sim);
    }
    return sum / 10.0;
}

int countWhere(const Simulation& sim, const std::function<bool(Vec2)>& inside) {
    int n = 0;
    for (const Pose& p : sim.poses()) {
        n += inside(p.position);
    }
    return n;
}
} // namespace

void TestModules::aggregationOnWhiteDisc() {
    // Explore; stop for good on the white floor.
    StateMachine m;
    Behaviour e = behaviour(BehaviourType::Exploration);
    e.randomWalkSteps = 50;
    Transition onWhite = always(1);
    onWhite.condition.type = ConditionType::WhiteFloor;
    Transition offWhite = always(0);
    offWhite.condition.type = ConditionType::GrayFloor;
    m.states.push_back({e, {onWhite}});
    m.states.push_back({behaviour(BehaviourType::Stop), {offWhite}});
    const double onDisc = meanOverSeeds(m, 600, [](const Simulation& sim) {
        return countWhere(sim, [&](Vec2 p) { return sim.arena().patches()[0].contains(p); });
    });
    qInfo("aggregation: %.1f of 20 robots on the white disc after 60 s (mean of 10 seeds)", onDisc);
    QVERIFY2(onDisc >= 12.0, qPrintable(QString("%1 of 20 robots on the white disc after 60 s").arg(onDisc)));
}

void TestModules::rightTriangleFollowingGreen() {
    // Explore until green is seen; then follow green; stop on a black floor. By area alone 3.3 robots would
    // be in each triangle.
    StateMachine m;
    Behaviour e = behaviour(BehaviourType::Exploration);
    e.randomWalkSteps = 50;
    Behaviour follow = behaviour(BehaviourType::ColourFollowing);
    follow.velocity = 1.0;
    follow.colour = Colour::Green;
    Transition seeGreen = always(1);
    seeGreen.condition.type = ConditionType::ColourDetection;
    seeGreen.condition.colour = Colour::Green;
    Transition onBlack = always(2);
    onBlack.condition.type = ConditionType::BlackFloor;
    Transition never = always(0);
    never.condition.probability = 0.0;
    m.states.push_back({e, {seeGreen}});
    m.states.push_back({follow, {onBlack}});
    m.states.push_back({behaviour(BehaviourType::Stop), {never}});
    const auto inTriangle = [](const Simulation& sim, double side) {
        return countWhere(sim,
                          [&](Vec2 p) { return p.x * side > 0.0 && sim.arena().floorGreyExact(p) == 0.0; });
    };
    const double right = meanOverSeeds(m, 1200, [&](const Simulation& sim) { return inTriangle(sim, 1.0); });
    const double left = meanOverSeeds(m, 1200, [&](const Simulation& sim) { return inTriangle(sim, -1.0); });
    qInfo("green corner: %.1f robots in the right triangle, %.1f in the left after 120 s", right, left);
    QVERIFY2(
        right >= 8.0 && right >= 3.0 * left,
        qPrintable(
            QString("after 120 s: %1 robots in the right triangle, %2 in the left").arg(right).arg(left)));
}

void TestModules::repulsionSpreadsOut() {
    Behaviour r = behaviour(BehaviourType::Repulsion);
    r.repulsion = 5.0;
    Behaviour a = behaviour(BehaviourType::Attraction);
    a.attraction = 5.0;
    const auto spacing = [](const Simulation& sim) { return meanNearestNeighbour(sim.poses()); };
    const double start = meanOverSeeds(single(behaviour(BehaviourType::Stop)), 1, spacing);
    const double repelled = meanOverSeeds(single(r), 600, spacing);
    const double attracted = meanOverSeeds(single(a), 600, spacing);
    qInfo("spacing: %.3f m at the start, %.3f after 60 s of repulsion, %.3f of attraction", start, repelled,
          attracted);
    QVERIFY2(repelled > 1.2 * start && attracted < start,
             qPrintable(QString("mean nearest-neighbour distance: start %1 m, after 60 s of repulsion %2 m, "
                                "of attraction %3 m")
                            .arg(start)
                            .arg(repelled)
                            .arg(attracted)));
}

QTEST_GUILESS_MAIN(TestModules)
#include "tst_modules.moc"
