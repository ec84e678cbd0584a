// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Differential drive and collisions as the reference simulator has them: distances covered, turning rates,
// wheel noise, the bounded drive force (a robot speeds up in 40 ms, pushes a stopped one at half speed and
// cannot push two), friction, and a crowd pushing into a corner that must stay inside the arena with robots
// overlapping no more than the reference's do.

#include "SimTestSupport.h"
#include "sim/Simulation.h"
#include "sim/arena/Arena.h"
#include "sim/control/RandomWalkController.h"
#include "sim/physics/PhysicsWorld.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#if defined(__linux__)
#include <dlfcn.h>
#endif
#include <limits>
#include <memory>
#include <vector>

using namespace dtf::sim;
using dtf::test::drive;
using dtf::test::kPi;
using dtf::test::placedRobots;

Q_DECLARE_METATYPE(dtf::sim::Vec2)

namespace {

constexpr double kV = epuck::kMaxWheelSpeed;

/// Steers its robot at full speed towards a target point. It reads the robot's true pose from the
/// simulation (a test device: real controllers only see RM3).
class SeekController final : public RobotController {
public:
    SeekController(const Simulation* const* simulation, int index, Vec2 target)
        : simulation_(simulation), index_(index), target_(target) {}

    void reset() override {}
    void step(const ReferenceModel3&, dtf::base::RandomGenerator&, Actuation& out) override {
        const RobotBody& self = (*simulation_)->robot(index_);
        const double error = normalizeAngle((target_ - self.position).angle() - self.heading);
        const double forward = std::max(0.0, std::cos(error));
        const double turn = std::clamp(2.0 * error, -1.0, 1.0);
        double left = forward - turn;
        double right = forward + turn;
        const double scale = kV / std::max({std::abs(left), std::abs(right), 1e-9});
        out.leftWheel = left * scale;
        out.rightWheel = right * scale;
        out.led = Colour::Yellow;
    }

private:
    const Simulation* const* simulation_;
    int index_;
    Vec2 target_;
};

/// Each robot its own fixed wheel speeds (left, right).
ControllerFactory wheels(std::vector<std::pair<double, double>> speeds) {
    return [speeds](int i) {
        const auto [l, r] = speeds[static_cast<std::size_t>(i)];
        return dtf::test::drive(l, r)(i);
    };
}

/// How far bodies may sink into each other or into a wall: one physics step's travel at full speed, 2.4 mm
/// (contacts are found once shapes overlap, as in the reference, whose robots sink up to 1.9 mm into each
/// other and 0.8 mm into its walls), and twice that for two robots meeting head-on at full speed.
constexpr double kStepTravel = epuck::kMaxWheelSpeed * Simulation::kControlStep / 5;
constexpr double kContactTolerance = kStepTravel + 0.0001;
constexpr double kHeadOnTolerance = 2.0 * kStepTravel + 0.0001;

/// Distance lost to the drive's bounded force when starting from rest at full speed: the speed grows by
/// F / m per unit of time, one physics step at a time.
double startUpLoss() {
    const double h = Simulation::kControlStep / PhysicsSettings{}.substeps;
    const double dv = epuck::kMaxDriveForce / epuck::kMass * h;
    double lost = 0.0;
    for (double v = dv; v < kV; v += dv) {
        lost += (kV - v) * h;
    }
    return lost;
}

struct Crowding {
    double worstWallPenetration = -1.0; ///< largest (radius - distance to the nearest wall), m
    double worstOverlap = -1.0;         ///< largest (2 radius - centre distance), m
    int badSteps = 0;                   ///< steps after which some robot broke the contact tolerance
    int firstBadStep = 0;
};

/// Steps `steps` times and checks after every step that no centre is closer than radius - kContactTolerance
/// to a wall and no two centres are closer than 2 radius - kContactTolerance. Returns the worst values seen;
/// warns once.
Crowding checkCrowd(Simulation& sim, int steps) {
    Crowding c;
    const double r = epuck::kBodyRadius;
    for (int s = 1; s <= steps; ++s) {
        sim.step();
        const auto robots = sim.robots();
        bool bad = false;
        for (std::size_t i = 0; i < robots.size(); ++i) {
            const Vec2 p = robots[i].position;
            const double wall = sim.arena().signedDistanceToWalls(p);
            c.worstWallPenetration = std::max(c.worstWallPenetration, r - wall);
            if (!sim.arena().contains(p, r - kContactTolerance)) {
                if (c.badSteps == 0 && !bad) {
                    qWarning("first violation, step %d: robot %zu at (%.6f, %.6f) is %.2f mm from the walls",
                             s, i, p.x, p.y, 1000.0 * wall);
                }
                bad = true;
            }
            for (std::size_t j = 0; j < i; ++j) {
                const double d = (robots[j].position - p).length();
                c.worstOverlap = std::max(c.worstOverlap, 2.0 * r - d);
                if (d < 2.0 * r - kContactTolerance) {
                    if (c.badSteps == 0 && !bad) {
                        qWarning("first violation, step %d: robots %zu and %zu are %.2f mm apart", s, j, i,
                                 1000.0 * d);
                    }
                    bad = true;
                }
            }
        }
        if (bad) {
            c.firstBadStep = c.badSteps == 0 ? s : c.firstBadStep;
            ++c.badSteps;
        }
    }
    return c;
}

} // namespace

class TestMotion : public QObject {
    Q_OBJECT

private slots:
    void driveStraight_data();
    void driveStraight();
    void wheelSpeedsAreClamped();
    void spinInPlace();
    void driveBackwards();
    void wheelNoise();
    void stopsAtWall_data();
    void stopsAtWall();
    void physicsStepsAreTheOnesTheTolerancesAssume();
    void headOnRobotsStopTouching();
    void pushingAStoppedRobot();
    void oneRobotCannotPushTwo();
    void frictionDragsAPushedRobot();
    void crowdInCorner_data();
    void crowdInCorner();
    void randomWalkStaysInside();
    void freeMotionIsTheSolversMotion();
    void adaptiveSubstepsKeepTheContacts();
    void box2dProfileTimersAreOff();
    void normalizeAngleIsRemainder();
};

void TestMotion::driveStraight_data() {
    QTest::addColumn<Vec2>("start");
    QTest::addColumn<double>("heading");
    QTest::newRow("along x") << Vec2{-0.6, 0.0} << 0.0;
    QTest::newRow("up and left") << Vec2{0.3, -0.4} << 2.0;
    QTest::newRow("down and left") << Vec2{0.5, 0.4} << -2.3;
}

void TestMotion::driveStraight() {
    QFETCH(Vec2, start);
    QFETCH(double, heading);
    // 12 cm/s for 10 s (100 steps), noise off: 1.2 m, less what the start from rest costs (0.9 mm: the
    // drive's 1.5 N takes the 0.4-kg body to full speed in two physics steps of 20 ms, 7.5 then 12 cm/s).
    DTF_VERIFY_NEAR(startUpLoss(), 0.0009, 1e-12);
    Simulation sim(Arena::paperHexagon(), placedRobots({{start, heading}}), drive(kV, kV));
    for (int s = 0; s < 100; ++s) {
        sim.step();
    }
    const Vec2 end = sim.robot(0).position;
    const double covered = (end - start).length();
    qInfo("covered %.6f m in 10 s", covered);
    DTF_VERIFY_NEAR(covered, 1.2, 0.06);                 // the acceptance bound, 5 %
    DTF_VERIFY_NEAR(covered, 1.2 - startUpLoss(), 1e-5); // what the rigid-body steps should give
    // Straight: no drift off the line, no turning.
    const Vec2 u{std::cos(heading), std::sin(heading)};
    DTF_VERIFY_NEAR(u.cross(end - start), 0.0, 1e-5);
    DTF_VERIFY_NEAR(normalizeAngle(sim.robot(0).heading - heading), 0.0, 1e-6);
    DTF_VERIFY_NEAR(sim.appliedWheelSpeeds()[0], kV, 0.0);
    DTF_VERIFY_NEAR(sim.appliedWheelSpeeds()[1], kV, 0.0);
}

void TestMotion::wheelSpeedsAreClamped() {
    // The robot clamps a controller's wheel speeds to +-12 cm/s.
    Simulation sim(Arena::paperHexagon(), placedRobots({{{-0.3, 0.0}, 0.0}}), drive(1.0, 5.0));
    for (int s = 0; s < 20; ++s) {
        sim.step();
    }
    QCOMPARE(sim.appliedWheelSpeeds()[0], kV);
    QCOMPARE(sim.appliedWheelSpeeds()[1], kV);
    DTF_VERIFY_NEAR(sim.robot(0).position.x, -0.3 + 0.24 - startUpLoss(), 1e-5);
    Simulation back(Arena::paperHexagon(), placedRobots({{{0.3, 0.0}, 0.0}}), drive(-1.0, -1.0));
    back.step();
    QCOMPARE(back.appliedWheelSpeeds()[0], -kV);
}

void TestMotion::spinInPlace() {
    // Wheels at -v and +v: omega = 2 v / 0.053 m = 4.528 rad/s, 0.4528 rad per step, no translation.
    const Vec2 start{0.2, -0.1};
    Simulation sim(Arena::paperHexagon(), placedRobots({{start, 0.0}}), drive(-kV, kV));
    const double perStep = 2.0 * kV / epuck::kWheelDistance * Simulation::kControlStep;
    double expected = 0.0;
    for (int s = 0; s < 10; ++s) {
        sim.step();
        expected += perStep;
        DTF_VERIFY_NEAR(normalizeAngle(sim.robot(0).heading - expected), 0.0, 1e-5);
        DTF_VERIFY_NEAR((sim.robot(0).position - start).length(), 0.0, 1e-6);
    }
    QVERIFY(sim.robot(0).heading >= -kPi && sim.robot(0).heading <= kPi);
    DTF_VERIFY_NEAR(perStep, 0.45283, 1e-5);
}

void TestMotion::driveBackwards() {
    Simulation sim(Arena::paperHexagon(), placedRobots({{{0.3, 0.1}, kPi / 2}}), drive(-kV, -kV));
    for (int s = 0; s < 30; ++s) {
        sim.step();
    }
    DTF_VERIFY_NEAR(sim.robot(0).position.x, 0.3, 1e-5);
    DTF_VERIFY_NEAR(sim.robot(0).position.y, 0.1 - 0.36 + startUpLoss(), 1e-5);
}

void TestMotion::wheelNoise() {
    // Each wheel speed v becomes v (1 + N(0, 0.05)): mean 12 cm/s, standard deviation 0.6 cm/s.
    SimulationSettings settings = placedRobots({{{0.0, 0.0}, 0.0}}, NoiseModel{});
    Simulation sim(Arena::paperHexagon(), std::move(settings), drive(-kV, kV));
    std::vector<double> speeds;
    for (int s = 0; s < 2000; ++s) {
        sim.step();
        QVERIFY(sim.appliedWheelSpeeds()[0] < 0.0 && sim.appliedWheelSpeeds()[1] > 0.0);
        speeds.push_back(-sim.appliedWheelSpeeds()[0]);
        speeds.push_back(sim.appliedWheelSpeeds()[1]);
    }
    double mean = 0.0;
    for (double v : speeds) {
        mean += v;
    }
    mean /= double(speeds.size());
    double var = 0.0;
    for (double v : speeds) {
        var += (v - mean) * (v - mean);
    }
    const double sd = std::sqrt(var / double(speeds.size() - 1));
    qInfo("wheel speeds with noise: mean %.5f m/s, standard deviation %.5f m/s", mean, sd);
    DTF_VERIFY_NEAR(mean, kV, 0.0006);
    DTF_VERIFY_NEAR(sd, 0.05 * kV, 0.0006);
}

void TestMotion::stopsAtWall_data() {
    QTest::addColumn<Vec2>("start");
    QTest::addColumn<double>("heading");
    QTest::newRow("top wall, head-on") << Vec2{0.0, 0.0} << kPi / 2;
    QTest::newRow("bottom wall, head-on") << Vec2{0.1, 0.0} << -kPi / 2;
    QTest::newRow("right vertex") << Vec2{0.2, 0.0} << 0.0;
    QTest::newRow("left vertex") << Vec2{0.0, 0.0} << kPi;
    QTest::newRow("slanted wall, head-on") << Vec2{0.0, 0.0} << kPi / 6;
    QTest::newRow("slanted wall, 30 deg off") << Vec2{0.0, 0.0} << 0.3;
    QTest::newRow("upper left wall") << Vec2{-0.2, 0.3} << 5 * kPi / 6;
}

void TestMotion::stopsAtWall() {
    QFETCH(Vec2, start);
    QFETCH(double, heading);
    // Full speed into a wall for 20 s (about 2.4 m of wheel travel): the robot ends up touching the wall's
    // inner face and never sinks into it by more than the contact tolerance.
    Simulation sim(Arena::paperHexagon(), placedRobots({{start, heading}}), drive(kV, kV));
    double worst = -1.0;
    for (int s = 0; s < 200; ++s) {
        sim.step();
        worst =
            std::max(worst, epuck::kBodyRadius - sim.arena().signedDistanceToWalls(sim.robot(0).position));
    }
    const Vec2 end = sim.robot(0).position;
    qInfo("ends at (%.4f, %.4f), %.2f mm from the walls; worst penetration %.2f mm", end.x, end.y,
          1000.0 * sim.arena().signedDistanceToWalls(end), 1000.0 * worst);
    QVERIFY2(sim.arena().contains(end, epuck::kBodyRadius - kContactTolerance), "the robot is not inside");
    QVERIFY2(!sim.arena().contains(end, epuck::kBodyRadius + 0.002), "the robot did not reach the wall");
    QVERIFY(worst <= kContactTolerance);
}

void TestMotion::physicsStepsAreTheOnesTheTolerancesAssume() {
    QCOMPARE(PhysicsSettings{}.substeps, 5);
}

void TestMotion::headOnRobotsStopTouching() {
    // Two robots 40 cm apart drive at each other at full speed and keep pushing: equal drives, so they stop
    // where they meet, touching, sunk into each other at the blow by no more than their approach in one
    // physics step and then pushed apart to Box2D's slop.
    Simulation sim(Arena::paperHexagon(), placedRobots({{{-0.2, 0.0}, 0.0}, {{0.2, 0.0}, kPi}}),
                   drive(kV, kV));
    double worst = -1.0;
    for (int s = 0; s < 60; ++s) {
        sim.step();
        worst = std::max(worst,
                         2.0 * epuck::kBodyRadius - (sim.robot(0).position - sim.robot(1).position).length());
    }
    qInfo("worst overlap %.2f mm; ends at x = %.4f and %.4f", 1000.0 * worst, sim.robot(0).position.x,
          sim.robot(1).position.x);
    QVERIFY(worst <= kHeadOnTolerance);
    QVERIFY(worst >= 0.0); // they did meet
    QVERIFY(2.0 * epuck::kBodyRadius - (sim.robot(0).position - sim.robot(1).position).length() < 0.001);
    DTF_VERIFY_NEAR(sim.robot(0).position.x, -epuck::kBodyRadius, kContactTolerance);
    DTF_VERIFY_NEAR(sim.robot(1).position.x, epuck::kBodyRadius, kContactTolerance);
    DTF_VERIFY_NEAR(sim.robot(0).position.y, 0.0, 1e-6);
}

void TestMotion::pushingAStoppedRobot() {
    // A robot drives into one whose wheels stand still. The stopped one's drive resists with the same
    // 1.5 N the pusher pushes with, so after the blow (an inelastic collision of equal masses) the pair
    // moves on at about half speed, as in the reference: 6 cm/s.
    Simulation sim(Arena::paperHexagon(), placedRobots({{{-0.3, 0.0}, 0.0}, {{0.0, 0.0}, 0.0}}),
                   wheels({{kV, kV}, {0.0, 0.0}}));
    for (int s = 0; s < 30; ++s) { // meet after about 2.0 s
        sim.step();
    }
    const Vec2 at = sim.robot(1).position;
    QVERIFY(at.x > 0.0);
    for (int s = 0; s < 20; ++s) {
        sim.step();
    }
    const double speed = (sim.robot(1).position.x - at.x) / 2.0;
    qInfo("pushed at %.4f m/s", speed);
    DTF_VERIFY_NEAR(speed, 0.5 * kV, 0.1 * kV);
    DTF_VERIFY_NEAR(sim.robot(1).position.x - sim.robot(0).position.x, 2.0 * epuck::kBodyRadius,
                    kContactTolerance);
}

void TestMotion::oneRobotCannotPushTwo() {
    // One robot against a row of two stopped ones: its 1.5 N against their 3 N. The row gives way a little
    // at the blow and then stands: the pusher is stopped.
    Simulation sim(Arena::paperHexagon(),
                   placedRobots({{{-0.3, 0.0}, 0.0}, {{0.0, 0.0}, 0.0}, {{0.0701, 0.0}, 0.0}}),
                   wheels({{kV, kV}, {0.0, 0.0}, {0.0, 0.0}}));
    for (int s = 0; s < 40; ++s) {
        sim.step();
    }
    const double at = sim.robot(2).position.x;
    for (int s = 0; s < 30; ++s) {
        sim.step();
    }
    qInfo("the row gave way %.2f mm at the blow, then %.3f mm in 3 s", 1000.0 * (at - 0.0701),
          1000.0 * (sim.robot(2).position.x - at));
    QVERIFY(at - 0.0701 < 0.02);
    DTF_VERIFY_NEAR(sim.robot(2).position.x, at, 0.0005);
    QVERIFY(sim.robot(0).position.x > -2.0 * epuck::kBodyRadius - 0.02); // the pusher did arrive
}

void TestMotion::frictionDragsAPushedRobot() {
    // A robot drives past a stopped one, offset sideways so that it strikes it 45 degrees off centre.
    // Without friction the stopped one could only be pushed along the line of centres (45 degrees); the
    // bodies' friction (0.49) drags it along the pusher's way too, so it leaves at a smaller angle.
    const double offset = 2.0 * epuck::kBodyRadius * std::sin(kPi / 4);
    Simulation sim(Arena::paperHexagon(), placedRobots({{{-0.3, offset}, 0.0}, {{0.0, 0.0}, 0.0}}),
                   wheels({{kV, kV}, {0.0, 0.0}}));
    for (int s = 0; s < 40; ++s) {
        sim.step();
    }
    const Vec2 moved = sim.robot(1).position;
    const double angle = std::atan2(-moved.y, moved.x);
    qInfo("pushed %.2f mm, at %.1f degrees below the pusher's way", 1000.0 * moved.length(),
          angle * 180 / kPi);
    QVERIFY(moved.length() > 0.001);
    QVERIFY(angle > 0.0 && angle < kPi / 4 - 0.05);
}

void TestMotion::crowdInCorner_data() {
    QTest::addColumn<bool>("steer");
    QTest::addColumn<bool>("noise");
    QTest::addColumn<int>("seed");
    QTest::newRow("steering, noise, seed 1") << true << true << 1;
    QTest::newRow("steering, noise, seed 2") << true << true << 2;
    QTest::newRow("steering, no noise, seed 3") << true << false << 3;
    QTest::newRow("straight at the corner, seed 4") << false << false << 4;
}

void TestMotion::crowdInCorner() {
    QFETCH(bool, steer);
    QFETCH(bool, noise);
    QFETCH(int, seed);
    // 20 robots at full speed towards the vertex (1, 0) for 1,000 steps.
    const Vec2 corner{1.0, 0.0};
    const Arena arena = Arena::paperHexagon();
    dtf::base::RandomGenerator rng(static_cast<std::uint64_t>(seed));
    std::vector<Pose> poses = StartDistribution{}.draw(arena, 20, epuck::kBodyRadius, rng);
    for (Pose& p : poses) {
        p.heading = (corner - p.position).angle();
    }
    SimulationSettings settings = placedRobots(poses, noise ? NoiseModel{} : NoiseModel::none());
    settings.seed = static_cast<std::uint64_t>(seed);
    const Simulation* simulation = nullptr;
    ControllerFactory controllers = drive(kV, kV, Colour::Yellow);
    if (steer) {
        controllers = [&simulation, corner](int i) {
            return std::make_unique<SeekController>(&simulation, i, corner);
        };
    }
    Simulation sim(arena, std::move(settings), controllers);
    simulation = &sim;
    const Crowding c = checkCrowd(sim, 1000);
    qInfo("worst wall penetration %.3f mm, worst overlap of two robots %.3f mm; %d of 1000 steps out of "
          "tolerance (the first: %d)",
          1000.0 * c.worstWallPenetration, 1000.0 * c.worstOverlap, c.badSteps, c.firstBadStep);
    QCOMPARE(c.badSteps, 0);
    // They did crowd: the robots ended up packed near the corner.
    double meanDistance = 0.0;
    for (const RobotBody& b : sim.robots()) {
        meanDistance += (b.position - corner).length() / sim.robotCount();
    }
    QVERIFY2(meanDistance < 0.35, qPrintable(QString::number(meanDistance)));
    QVERIFY(c.worstOverlap > -0.001);              // some robots touched
    QCOMPARE(sim.physics().missedContacts(), 0LL); // no robot judged out of reach was reached
}

void TestMotion::randomWalkStaysInside() {
    SimulationSettings settings;
    settings.seed = 99;
    Simulation sim(Arena::paperHexagon(), settings, RandomWalkController::factory());
    const Crowding c = checkCrowd(sim, 1200);
    qInfo("random walk: worst wall penetration %.3f mm, worst overlap %.3f mm; %d of 1200 steps out of "
          "tolerance",
          1000.0 * c.worstWallPenetration, 1000.0 * c.worstOverlap, c.badSteps);
    QCOMPARE(c.badSteps, 0);
    QCOMPARE(sim.physics().missedContacts(), 0LL);
    QVERIFY(sim.physics().freeRobotSteps() > 1200 * 10); // most robots, most of the time
}

/// Wheel speeds that change every step: starts, stops, turns on the spot and reversals.
class ChangingWheels final : public RobotController {
public:
    void reset() override { step_ = 0; }
    void step(const ReferenceModel3&, dtf::base::RandomGenerator&, Actuation& out) override {
        ++step_;
        out.leftWheel = kV * std::sin(0.31 * step_);
        out.rightWheel = kV * std::cos(0.17 * step_);
        if (step_ % 23 < 3) {
            out.leftWheel = out.rightWheel = 0.0;
        }
    }

private:
    int step_ = 0;
};

void TestMotion::freeMotionIsTheSolversMotion() {
    // A robot alone in the middle of the arena moves by FreeMotion; stepped by Box2D's solver instead
    // (motor joint, five sub-steps) it must go the same way: the two differ by float rounding only.
    for (const Vec2 start : {Vec2{0.0, 0.0}, Vec2{-0.2, 0.3}}) {
        PhysicsSettings solver;
        solver.freeMotion = false;
        solver.adaptiveSubsteps = false;
        SimulationSettings a = placedRobots({{start, 0.4}}, NoiseModel::none());
        SimulationSettings b = a;
        b.physics = solver;
        const ControllerFactory wheels = [](int) { return std::make_unique<ChangingWheels>(); };
        Simulation free(Arena::paperHexagon(), a, wheels), solved(Arena::paperHexagon(), b, wheels);
        double worst = 0.0, worstHeading = 0.0;
        for (int s = 0; s < 150; ++s) {
            free.step();
            solved.step();
            worst = std::max(worst, (free.robot(0).position - solved.robot(0).position).length());
            worstHeading = std::max(
                worstHeading, std::abs(normalizeAngle(free.robot(0).heading - solved.robot(0).heading)));
        }
        qInfo("from (%.1f, %.1f): %.3f m travelled; largest difference %.2g m, %.2g rad", start.x, start.y,
              (free.robot(0).position - start).length(), worst, worstHeading);
        QCOMPARE(free.physics().freeRobotSteps(), 150LL);
        QCOMPARE(solved.physics().freeRobotSteps(), 0LL);
        QVERIFY(worst < 1e-5);
        QVERIFY(worstHeading < 1e-5);
    }
}

void TestMotion::adaptiveSubstepsKeepTheContacts() {
    // Fewer sub-steps only where no pair closes fast: the crowd in the corner with the fixed five
    // sub-steps and with the adaptive ones sinks no deeper than the tolerance either way, and the adaptive
    // run does take fewer.
    for (const bool adaptive : {false, true}) {
        const Arena arena = Arena::paperHexagon();
        dtf::base::RandomGenerator rng(7);
        std::vector<Pose> poses = StartDistribution{}.draw(arena, 20, epuck::kBodyRadius, rng);
        for (Pose& p : poses) {
            p.heading = (Vec2{1.0, 0.0} - p.position).angle();
        }
        SimulationSettings settings = placedRobots(poses);
        settings.physics.adaptiveSubsteps = adaptive;
        Simulation sim(arena, std::move(settings), drive(kV, kV));
        long long substeps = 0;
        Crowding c;
        for (int s = 0; s < 400; ++s) {
            const Crowding one = checkCrowd(sim, 1);
            c.badSteps += one.badSteps;
            c.worstOverlap = std::max(c.worstOverlap, one.worstOverlap);
            substeps += sim.physics().lastSubsteps();
        }
        qInfo("%s sub-steps: %.2f per step on average, worst overlap %.3f mm",
              adaptive ? "adaptive" : "fixed", substeps / 400.0, 1000.0 * c.worstOverlap);
        QCOMPARE(c.badSteps, 0);
        if (adaptive) {
            QVERIFY(substeps < 400 * 5);
        } else {
            QCOMPARE(substeps, 400LL * 5);
        }
    }
}

void TestMotion::box2dProfileTimersAreOff() {
    // PhysicsWorld replaces Box2D's step timers (148 clock reads per step of 20 robots). Box2D's own
    // profile shows whether its calls reach ours: with the library's timers, 50 steps of 100 robots take
    // well over a microsecond and the profile says so.
    const Arena arena = Arena::paperHexagon();
    PhysicsWorld world(arena, 100, epuck::kBodyRadius, PhysicsSettings{});
    for (int i = 0; i < 100; ++i) {
        world.setPose(i, {-0.5 + 0.1 * (i % 10), -0.5 + 0.1 * (i / 10)}, 0.1 * i);
        world.setVelocity(i, {0.1, 0.05}, 1.0);
    }
    double profiled = 0.0;
    for (int k = 0; k < 50; ++k) {
        world.step(Simulation::kControlStep);
        profiled += world.box2dProfiledMilliseconds();
    }
    QCOMPARE(profiled, 0.0);
    QVERIFY(world.position(0).x != -0.5); // the world did step
#if defined(__linux__)
    // All three members, not only the one the profile shows: the program's definitions are the ones
    // bound, not the library's own.
    void* const box2d = dlopen("libbox2d.so.2", RTLD_NOLOAD | RTLD_LAZY);
    QVERIFY(box2d != nullptr);
    for (const char* name : {"_ZN7b2TimerC1Ev", "_ZN7b2Timer5ResetEv", "_ZNK7b2Timer15GetMillisecondsEv"}) {
        void* const bound = dlsym(RTLD_DEFAULT, name);
        void* const library = dlsym(box2d, name);
        QVERIFY2(bound != nullptr && library != nullptr && bound != library, name);
    }
    dlclose(box2d);
#endif
}

void TestMotion::normalizeAngleIsRemainder() {
    // normalizeAngle() computes std::remainder(a, 2 pi) its own way (faster); it must give the same bits,
    // above all next to the half-turn boundaries where the quotient's rounding picks the wrong turn.
    constexpr double twoPi = 2.0 * kPi;
    const auto same = [&](double a) {
        const double got = normalizeAngle(a), want = std::remainder(a, twoPi);
        if (std::memcmp(&got, &want, sizeof got) == 0) {
            return true;
        }
        qWarning("normalizeAngle(%.17g) = %.17g, remainder = %.17g", a, got, want);
        return false;
    };
    dtf::base::RandomGenerator rng(7);
    for (int i = 0; i < 1'000'000; ++i) {
        QVERIFY(same(rng.uniform(-1e4, 1e4)));
    }
    for (int k = -2001; k <= 2001; k += 2) { // odd multiples of pi and their neighbours, a few ulps apart
        double a = k * kPi;
        for (int u = 0; u < 4; ++u) {
            a = std::nextafter(a, -1e9);
        }
        for (int u = 0; u < 8; ++u, a = std::nextafter(a, 1e9)) {
            QVERIFY(same(a));
        }
    }
    for (double a : {kPi, -kPi, twoPi, -twoPi, 1e15, -3e16, 1e300, 0.0, -0.0}) {
        QVERIFY(same(a));
    }
    QVERIFY(std::isnan(normalizeAngle(std::numeric_limits<double>::quiet_NaN())));
    QVERIFY(std::isnan(normalizeAngle(std::numeric_limits<double>::infinity())));
}

QTEST_GUILESS_MAIN(TestMotion)
#include "tst_motion.moc"
