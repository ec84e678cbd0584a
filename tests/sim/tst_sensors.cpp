// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The e-puck's sensors and what RM3 makes of them, for robots placed by hand (docs/model.md, "Proximity" to
// "Reference model RM3"): ground, proximity, range-and-bearing and the omnidirectional camera.

#include "SimTestSupport.h"
#include "sim/Simulation.h"
#include "sim/arena/Arena.h"
#include "sim/control/RandomWalkController.h"
#include "sim/robot/GroundSensor.h"
#include "sim/robot/NeighbourGrid.h"
#include "sim/robot/OmnidirectionalCamera.h"
#include "sim/robot/ProximitySensor.h"
#include "sim/robot/RangeAndBearing.h"
#include "sim/robot/ReferenceModel3.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <set>
#include <span>
#include <vector>

using namespace dtf::sim;
using dtf::test::body;
using dtf::test::degrees;
using dtf::test::kHalfSqrt3;
using dtf::test::kPi;
using dtf::test::neighboursOf;
using dtf::test::placedRobots;
using dtf::test::standStill;

Q_DECLARE_METATYPE(dtf::sim::Vec2)

namespace {

/// A robot placed so that the ray of sensor `sensor` leaves its ring `gap` metres (perpendicular) inside wall
/// `wall`, near the wall's middle, at `incidence` radians from the wall's normal. The ray then meets the wall
/// after gap / cos(incidence) metres.
RobotBody facingWall(const Arena& arena, int wall, int sensor, double gap, double incidence) {
    const Wall& w = arena.walls()[static_cast<std::size_t>(wall)];
    const Vec2 along = (w.b - w.a) / (w.b - w.a).length();
    const Vec2 n = w.inwardNormal;
    const Vec2 ray = -n * std::cos(incidence) + along * std::sin(incidence);
    const Vec2 origin = (w.a + w.b) * 0.5 + n * gap;
    const Vec2 centre = origin - ray * ProximitySensor::kRingRadius;
    const double heading = normalizeAngle(
        ray.angle() - ProximitySensor::rayDirections()[static_cast<std::size_t>(sensor)].angle());
    return body(centre, heading);
}

ProximitySensor::Readings readProximity(const RobotBody& self, const Arena& arena) {
    const ProximitySensor sensor(0.0);
    dtf::base::RandomGenerator rng(1);
    ProximitySensor::Readings out{};
    sensor.read(self, {}, arena, rng, out);
    return out;
}

std::vector<CameraBlob> look(const std::vector<RobotBody>& robots, int self, const Arena& arena,
                             const std::vector<Colour>& blockColours) {
    const std::vector<Neighbour> near = neighboursOf(robots, self);
    std::vector<CameraBlob> out;
    CameraSummary summary;
    OmnidirectionalCamera{}.capture(robots[static_cast<std::size_t>(self)], near, robots, arena, blockColours,
                                    summary, &out);
    return out;
}

/// What RM3 should make of a list of blobs: per colour, the count and the sum of direction / (d_cm + 1).
CameraSummary summarise(std::span<const CameraBlob> blobs) {
    CameraSummary s;
    for (const CameraBlob& b : blobs) {
        const auto c = static_cast<std::size_t>(b.colour);
        ++s.count[c];
        s.vector[c] += b.direction * (1.0 / (b.distanceCm + 1.0));
    }
    return s;
}

/// Largest difference between two summaries (counts and vector components).
double summaryDifference(const CameraSummary& a, const CameraSummary& b) {
    double d = 0.0;
    for (std::size_t c = 0; c < a.count.size(); ++c) {
        d = std::max(d, std::abs(double(a.count[c] - b.count[c])));
        d = std::max(d, std::abs(a.vector[c].x - b.vector[c].x));
        d = std::max(d, std::abs(a.vector[c].y - b.vector[c].y));
    }
    return d;
}

std::vector<CameraBlob> look(const std::vector<RobotBody>& robots, int self, const Arena& arena,
                             Colour walls) {
    return look(robots, self, arena, std::vector<Colour>(arena.blocks().size(), walls));
}

int countColour(const std::vector<CameraBlob>& blobs, Colour c) {
    return static_cast<int>(
        std::count_if(blobs.begin(), blobs.end(), [c](const CameraBlob& b) { return b.colour == c; }));
}

/// The blob an LED at world point `led` makes for the observer `self`: distance (cm) and angle (robot frame).
struct ExpectedBlob {
    double distanceCm;
    double angle;
};

ExpectedBlob expectedBlob(const RobotBody& self, Vec2 led) {
    const double dx = led.x - self.position.x;
    const double dy = led.y - self.position.y;
    return {100.0 * std::hypot(dx, dy), normalizeAngle(std::atan2(dy, dx) - self.heading)};
}

/// The LEDs of a robot in world coordinates, from its pose by hand.
std::vector<Vec2> ledsOf(const RobotBody& r) {
    std::vector<Vec2> out;
    for (const Vec2& l : epuck::kLedPositions) {
        const double c = std::cos(r.heading), s = std::sin(r.heading);
        out.push_back({r.position.x + c * l.x - s * l.y, r.position.y + s * l.x + c * l.y});
    }
    return out;
}

/// True when some blob has the given colour, distance and angle.
bool hasBlob(std::span<const CameraBlob> blobs, Colour c, ExpectedBlob e, double tolerance) {
    return std::any_of(blobs.begin(), blobs.end(), [&](const CameraBlob& b) {
        return b.colour == c && std::abs(b.distanceCm - e.distanceCm) <= tolerance &&
               std::abs(normalizeAngle(b.angle() - e.angle)) <= tolerance;
    });
}

} // namespace

class TestSensors : public QObject {
    Q_OBJECT

private slots:
    // Ground.
    void groundReadingsWithoutNoise_data();
    void groundReadingsWithoutNoise();
    void groundSensorsSitAtTheirOffsets_data();
    void groundSensorsSitAtTheirOffsets();
    void groundReadingsWithNoise_data();
    void groundReadingsWithNoise();
    void groundValueAfterFiveSteps();
    void groundValueFollowsTheLastFiveSteps();
    void groundValueWithReferenceNoise();

    // Proximity.
    void proximityValueCurve();
    void proximityAngles();
    void proximityWallStraight_data();
    void proximityWallStraight();
    void proximityWallOblique_data();
    void proximityWallOblique();
    void proximityWallOutOfReach();
    void proximityRobotInFront_data();
    void proximityRobotInFront();
    void proximityInSimulation();
    void proximityRayStartingInsideABody();
    void proximityNoise();

    // Range-and-bearing.
    void rabInsideAndOutsideRange();
    void rabBearingInReceiverFrame_data();
    void rabBearingInReceiverFrame();
    void rabLossRate();
    void rabInSimulation();
    void rabLineOfSight();
    void rabMessageBuffer();

    // Neighbours.
    void neighbourGridMatchesAllPairs_data();
    void neighbourGridMatchesAllPairs();

    // Camera.
    void cameraConstants();
    void cameraSeesWallColourChangeAt60s();
    void cameraSeesGreenBlocksAlways();
    void cameraSeesLitRobot();
    void cameraDoesNotSeeUnlitRobot();
    void cameraSeesOverRobots();
    void cameraWallLedsHiddenOnlyNearTheirEnd_data();
    void cameraWallLedsHiddenOnlyNearTheirEnd();
    void cameraRange_data();
    void cameraRange();
    void cameraWallRange();
    void cameraDropsCloseBlobs();
    void cameraSeesControllerLeds();
    void cameraSummaryMatchesBlobs();
};

// --- Neighbours --------------------------------------------------------------------------------------

void TestSensors::neighbourGridMatchesAllPairs_data() {
    QTest::addColumn<int>("robots");
    QTest::addColumn<double>("halfWidth");
    QTest::newRow("20 in the paper's box: all pairs") << 20 << 1.0;
    QTest::newRow("100 at the paper's density: all pairs") << 100 << 2.24;
    QTest::newRow("400 at the paper's density: grid") << 400 << 4.47;
    QTest::newRow("400 packed: grid") << 400 << 2.0;
}

void TestSensors::neighbourGridMatchesAllPairs() {
    // The grid must give exactly the lists of a brute-force search, in index order, whichever path runs.
    QFETCH(int, robots);
    QFETCH(double, halfWidth);
    constexpr double reach = 0.5;
    dtf::base::RandomGenerator rng(7);
    std::vector<RobotBody> bodies(static_cast<std::size_t>(robots));
    for (RobotBody& b : bodies) {
        b.position = {halfWidth * (2.0 * rng.uniform() - 1.0), halfWidth * (2.0 * rng.uniform() - 1.0)};
    }
    bodies[1].position = bodies[0].position + Vec2{reach, 0.0}; // exactly at the reach: included
    NeighbourGrid grid({-halfWidth, -halfWidth}, {halfWidth, halfWidth}, reach);
    std::vector<std::vector<Neighbour>> lists(bodies.size());
    int total = 0;
    for (int step = 0; step < 3; ++step) { // reused state must not leak between calls
        grid.find(bodies, lists);
        total = 0;
        for (std::size_t i = 0; i < bodies.size(); ++i) {
            std::vector<int> expected;
            for (std::size_t j = 0; j < bodies.size(); ++j) {
                if (j != i && (bodies[j].position - bodies[i].position).squaredLength() <= reach * reach) {
                    expected.push_back(static_cast<int>(j));
                }
            }
            QCOMPARE(lists[i].size(), expected.size());
            for (std::size_t k = 0; k < expected.size(); ++k) {
                const Neighbour& n = lists[i][k];
                QCOMPARE(n.index, expected[k]);
                const Vec2 d = bodies[static_cast<std::size_t>(n.index)].position - bodies[i].position;
                QVERIFY(std::abs(n.offset.x - d.x) < 1e-15 && std::abs(n.offset.y - d.y) < 1e-15);
                QVERIFY(std::abs(n.distance - d.length()) < 1e-15);
            }
            total += static_cast<int>(expected.size());
        }
        for (RobotBody& b : bodies) { // move everyone a little
            b.position += Vec2{0.05 * (rng.uniform() - 0.5), 0.05 * (rng.uniform() - 0.5)};
        }
    }
    QVERIFY(total > robots); // the case is not empty
}

// --- Ground ------------------------------------------------------------------------------------------

namespace {
/// The three ground readings, without noise, of a robot at `position` facing `heading` in the paper's arena.
GroundSensor::Readings groundWithoutNoise(Vec2 position, double heading) {
    const Arena arena = Arena::paperHexagon();
    const GroundSensor sensor(0.0);
    dtf::base::RandomGenerator rng(3);
    GroundSensor::Readings r{};
    sensor.read(body(position, heading), arena, rng, r);
    return r;
}
} // namespace

void TestSensors::groundReadingsWithoutNoise_data() {
    QTest::addColumn<Vec2>("position");
    QTest::addColumn<double>("heading");
    QTest::addColumn<double>("expected");
    QTest::newRow("black: left triangle") << Vec2{-0.8, 0.0} << 0.0 << 0.0;
    QTest::newRow("black: right triangle, facing left") << Vec2{0.8, 0.1} << kPi << 0.0;
    QTest::newRow("black: white disc over the right triangle") << Vec2{0.55, 0.0} << 0.0 << 0.0;
    QTest::newRow("gray: above the disc") << Vec2{0.0, 0.75} << 0.0 << 0.5;
    QTest::newRow("gray: facing the top wall") << Vec2{0.0, 0.75} << kPi / 2 << 0.5;
    QTest::newRow("white: centre") << Vec2{0.0, 0.0} << 1.0 << 1.0;
    QTest::newRow("white: in the disc") << Vec2{-0.2, -0.4} << -2.0 << 1.0;
}

void TestSensors::groundReadingsWithoutNoise() {
    QFETCH(Vec2, position);
    QFETCH(double, heading);
    QFETCH(double, expected);
    const GroundSensor::Readings r = groundWithoutNoise(position, heading);
    for (double v : r) {
        QCOMPARE(v, expected);
    }
}

void TestSensors::groundSensorsSitAtTheirOffsets_data() {
    // The white disc (radius 0.65 m, centred) against the grey above it; the sensors 3 cm ahead of the
    // centre, 9 mm apart (right, middle, left). Worked by hand: where the body is matters less than where
    // each sensor is.
    QTest::addColumn<Vec2>("position");
    QTest::addColumn<double>("heading");
    QTest::addColumn<double>("right");
    QTest::addColumn<double>("middle");
    QTest::addColumn<double>("left");
    // Centre 2.5 cm outside the disc, facing it: the sensors at y = 0.645, inside (0.64506 < 0.65).
    QTest::newRow("just off the edge, facing it") << Vec2{0.0, 0.675} << -kPi / 2 << 1.0 << 1.0 << 1.0;
    // The same place facing away: the sensors at y = 0.705, outside.
    QTest::newRow("just off the edge, facing away") << Vec2{0.0, 0.675} << kPi / 2 << 0.5 << 0.5 << 0.5;
    // Centre outside (0.655), facing along the edge (+x): sensors at (0.03, 0.646 / 0.655 / 0.664), at
    // 0.6467, 0.6557 and 0.6647 m from the centre: only the right one is over the disc.
    QTest::newRow("along the edge") << Vec2{0.0, 0.655} << 0.0 << 1.0 << 0.5 << 0.5;
    // Centre inside (0.64), facing away: sensors at y = 0.67: all grey although the body is on white.
    QTest::newRow("on the disc, facing out") << Vec2{0.0, 0.64} << kPi / 2 << 0.5 << 0.5 << 0.5;
}

void TestSensors::groundSensorsSitAtTheirOffsets() {
    QFETCH(Vec2, position);
    QFETCH(double, heading);
    QFETCH(double, right);
    QFETCH(double, middle);
    QFETCH(double, left);
    const GroundSensor::Readings r = groundWithoutNoise(position, heading);
    QCOMPARE(r[0], right);
    QCOMPARE(r[1], middle);
    QCOMPARE(r[2], left);
}

void TestSensors::groundReadingsWithNoise_data() {
    QTest::addColumn<Vec2>("position");
    QTest::addColumn<double>("expected");
    QTest::newRow("black") << Vec2{-0.8, 0.0} << 0.0;
    QTest::newRow("gray") << Vec2{0.0, 0.75} << 0.5;
    QTest::newRow("white") << Vec2{0.0, 0.0} << 1.0;
}

void TestSensors::groundReadingsWithNoise() {
    QFETCH(Vec2, position);
    QFETCH(double, expected);
    const Arena arena = Arena::paperHexagon();
    const GroundSensor sensor(0.05);
    dtf::base::RandomGenerator rng(5);
    const RobotBody robot = body(position, 0.0);
    double lo = 1.0, hi = 0.0, sum = 0.0;
    int clamped = 0;
    const int n = 3000;
    for (int k = 0; k < n; ++k) {
        GroundSensor::Readings r{};
        sensor.read(robot, arena, rng, r);
        for (double v : r) {
            QVERIFY2(std::abs(v - expected) <= 0.05 + 1e-12, qPrintable(QString::number(v, 'g', 17)));
            QVERIFY(v >= 0.0 && v <= 1.0);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            sum += v;
            clamped += (v == 0.0 || v == 1.0);
        }
    }
    const double mean = sum / (3.0 * n);
    if (expected == 0.5) {
        // Uniform noise of half-width 0.05 fills the whole band and averages out.
        QVERIFY2(lo < 0.452 && hi > 0.548, qPrintable(QStringLiteral("%1 .. %2").arg(lo).arg(hi)));
        DTF_VERIFY_NEAR(mean, 0.5, 0.002);
        QCOMPARE(clamped, 0);
    } else {
        // Black and white: half the draws fall outside [0, 1] and are clamped.
        DTF_VERIFY_NEAR(clamped / (3.0 * n), 0.5, 0.03);
        DTF_VERIFY_NEAR(mean, expected == 0.0 ? 0.0125 : 0.9875, 0.002);
    }
}

void TestSensors::groundValueAfterFiveSteps() {
    Simulation sim(
        Arena::paperHexagon(),
        placedRobots({{{-0.8, 0.0}, 0.0}, {{0.0, 0.0}, 0.0}, {{0.0, 0.75}, 0.0}, {{0.8, 0.0}, kPi}}),
        standStill());
    const double expected[4] = {0.0, 1.0, 0.5, 0.0};
    for (int s = 0; s < 5; ++s) {
        sim.step();
    }
    for (int i = 0; i < 4; ++i) {
        QCOMPARE(sim.referenceModel(i).groundValue(), expected[i]);
        for (double v : sim.referenceModel(i).groundReadings()) {
            QCOMPARE(v, expected[i]);
        }
    }
}

void TestSensors::groundValueFollowsTheLastFiveSteps() {
    // RM3 keeps 5 steps x 3 readings and needs more than 10 of the 15 black (or white).
    Simulation sim(Arena::paperHexagon(), placedRobots({{{0.0, 0.0}, 0.0}}), standStill());
    for (int s = 0; s < 3; ++s) {
        sim.step();
        QCOMPARE(sim.referenceModel(0).groundValue(), 0.5); // 9 white readings or fewer: undecided
    }
    for (int s = 0; s < 5; ++s) {
        sim.step();
    }
    QCOMPARE(sim.referenceModel(0).groundValue(), 1.0);
    // Onto black: 12 white + 3 black, 9 + 6, 6 + 9, 3 + 12.
    sim.setPose(0, {{-0.8, 0.0}, 0.0});
    const double expected[5] = {1.0, 0.5, 0.5, 0.0, 0.0};
    for (double e : expected) {
        sim.step();
        QCOMPARE(sim.referenceModel(0).groundValue(), e);
    }
}

void TestSensors::groundValueWithReferenceNoise() {
    // With the reference's noise (+-0.05) white and gray are always recognised; a black reading is below
    // the 0.03 threshold with probability 0.8 only, so RM3's 11-of-15 rule misses black now and then.
    Simulation sim(Arena::paperHexagon(),
                   placedRobots({{{-0.8, 0.0}, 0.0}, {{0.0, 0.0}, 0.0}, {{0.0, 0.75}, 0.0}}, NoiseModel{}),
                   standStill());
    int blackSeen = 0;
    const int steps = 600;
    for (int s = 0; s < steps; ++s) {
        sim.step();
        if (s >= 4) {
            QCOMPARE(sim.referenceModel(1).groundValue(), 1.0);
            QCOMPARE(sim.referenceModel(2).groundValue(), 0.5);
            const double b = sim.referenceModel(0).groundValue();
            QVERIFY(b == 0.0 || b == 0.5);
            blackSeen += b == 0.0;
        }
    }
    const double fraction = blackSeen / double(steps - 4);
    qInfo("RM3 reports black on %.1f %% of the steps over a black floor with ground noise 0.05",
          100.0 * fraction);
    // P(Binomial(15, 0.8) > 10) = 0.836; the windows overlap, so allow a wide band.
    QVERIFY2(fraction > 0.7 && fraction < 0.95, qPrintable(QString::number(fraction)));
}

// --- Proximity ---------------------------------------------------------------------------------------

void TestSensors::proximityValueCurve() {
    // 298.701 x^2 - 36.8961 x + 1.08212, clamped to [0, 1]; computed by hand.
    QCOMPARE(ProximitySensor::valueAtDistance(0.0), 1.0); // 1.08212 clamped
    DTF_VERIFY_NEAR(ProximitySensor::valueAtDistance(0.005), 0.905107025, 1e-12);
    DTF_VERIFY_NEAR(ProximitySensor::valueAtDistance(0.01), 0.7430291, 1e-12);
    DTF_VERIFY_NEAR(ProximitySensor::valueAtDistance(0.02), 0.4636784, 1e-12);
    DTF_VERIFY_NEAR(ProximitySensor::valueAtDistance(0.03), 0.2440679, 1e-12);
    DTF_VERIFY_NEAR(ProximitySensor::valueAtDistance(0.04), 0.0841976, 1e-12);
    DTF_VERIFY_NEAR(ProximitySensor::valueAtDistance(0.045), 0.026665025, 1e-12);
    QCOMPARE(ProximitySensor::valueAtDistance(0.05), 0.0); // -0.0159 clamped
    QCOMPARE(ProximitySensor::kRingRadius, 0.036);
    QCOMPARE(ProximitySensor::kRayLength, 0.05);
}

void TestSensors::proximityAngles() {
    const double divisors[8] = {10.5884, 3.5999, 2.0, 1.2, 0.8571, 0.6667, 0.5806, 0.5247};
    const double approxDegrees[8] = {17, 50, 90, 150, -150, -90, -50, -17};
    for (int i = 0; i < 8; ++i) {
        const double a = ProximitySensor::angles()[static_cast<std::size_t>(i)];
        DTF_VERIFY_NEAR(a, normalizeAngle(kPi / divisors[i]), 1e-12);
        DTF_VERIFY_NEAR(a, degrees(approxDegrees[i]), degrees(0.1));
        const Vec2 u = ProximitySensor::directions()[static_cast<std::size_t>(i)];
        DTF_VERIFY_NEAR(u.x, std::cos(a), 1e-15);
        DTF_VERIFY_NEAR(u.y, std::sin(a), 1e-15);
        // The rays are cast where the reference's ring casts them: 11.25 + 45 i degrees, not at the
        // reported angles (up to 40 degrees apart, for sensor 6).
        const Vec2 ray = ProximitySensor::rayDirections()[static_cast<std::size_t>(i)];
        DTF_VERIFY_NEAR(ray.angle(), normalizeAngle(degrees(11.25 + 45.0 * i)), 1e-12);
        DTF_VERIFY_NEAR(ray.length(), 1.0, 1e-15);
    }
    DTF_VERIFY_NEAR(
        normalizeAngle(ProximitySensor::rayDirections()[6].angle() - ProximitySensor::angles()[6]),
        degrees(-78.75 + 50.0), degrees(0.1));
}

void TestSensors::proximityWallStraight_data() {
    QTest::addColumn<int>("wall");
    QTest::addColumn<int>("sensor");
    QTest::addColumn<double>("distance");
    int k = 0;
    for (int sensor = 0; sensor < 8; ++sensor) {
        for (double x : {0.002, 0.01, 0.025, 0.04, 0.047}) {
            const int wall = k++ % 6;
            QTest::addRow("sensor %d, wall %d, %.3f m", sensor, wall, x) << wall << sensor << x;
        }
    }
}

void TestSensors::proximityWallStraight() {
    QFETCH(int, wall);
    QFETCH(int, sensor);
    QFETCH(double, distance);
    const Arena arena = Arena::paperHexagon();
    const RobotBody robot = facingWall(arena, wall, sensor, distance, 0.0);
    QVERIFY(arena.contains(robot.position, epuck::kBodyRadius));
    const ProximitySensor::Readings r = readProximity(robot, arena);
    const double expected = ProximitySensor::valueAtDistance(distance);
    QVERIFY(expected > 0.0);
    DTF_VERIFY_NEAR(r[static_cast<std::size_t>(sensor)], expected, 1e-9);
    // Sensors facing away from the wall (or along it) see nothing.
    const Vec2 n = arena.walls()[static_cast<std::size_t>(wall)].inwardNormal;
    for (int j = 0; j < 8; ++j) {
        const Vec2 u = ProximitySensor::rayDirections()[static_cast<std::size_t>(j)].rotated(robot.heading);
        if (u.dot(n) >= -1e-9) {
            QCOMPARE(r[static_cast<std::size_t>(j)], 0.0);
        }
    }
}

void TestSensors::proximityWallOblique_data() {
    QTest::addColumn<int>("wall");
    QTest::addColumn<int>("sensor");
    QTest::addColumn<double>("gap");
    QTest::addColumn<double>("incidenceDegrees");
    QTest::newRow("30 deg, 1 cm gap") << 1 << 0 << 0.01 << 30.0;
    QTest::newRow("30 deg, 3 cm gap") << 1 << 3 << 0.03 << 30.0;
    QTest::newRow("45 deg, 1 cm gap") << 4 << 2 << 0.01 << 45.0;
    QTest::newRow("45 deg, 3 cm gap") << 0 << 5 << 0.03 << 45.0;
    QTest::newRow("-45 deg, 2 cm gap") << 3 << 1 << 0.02 << -45.0;
    QTest::newRow("60 deg, 2 cm gap") << 2 << 6 << 0.02 << 60.0;
    QTest::newRow("60 deg, 2.35 cm gap") << 5 << 7 << 0.0235 << 60.0;
    QTest::newRow("75 deg, 3 cm gap: 11.6 cm along the ray") << 1 << 4 << 0.03 << 75.0;
    QTest::newRow("30 deg, 4.5 cm gap: 5.2 cm along the ray") << 1 << 2 << 0.045 << 30.0;
}

void TestSensors::proximityWallOblique() {
    QFETCH(int, wall);
    QFETCH(int, sensor);
    QFETCH(double, gap);
    QFETCH(double, incidenceDegrees);
    const Arena arena = Arena::paperHexagon();
    const double incidence = degrees(incidenceDegrees);
    const RobotBody robot = facingWall(arena, wall, sensor, gap, incidence);
    QVERIFY(arena.contains(robot.position, epuck::kBodyRadius));
    const double x = gap / std::cos(incidence);
    const double expected = x <= ProximitySensor::kRayLength ? ProximitySensor::valueAtDistance(x) : 0.0;
    DTF_VERIFY_NEAR(readProximity(robot, arena)[static_cast<std::size_t>(sensor)], expected, 1e-9);
}

void TestSensors::proximityWallOutOfReach() {
    const Arena arena = Arena::paperHexagon();
    for (double x : {0.0501, 0.06, 0.1, 0.3}) {
        for (int sensor = 0; sensor < 8; ++sensor) {
            const RobotBody robot = facingWall(arena, 1, sensor, x, 0.0);
            QCOMPARE(readProximity(robot, arena)[static_cast<std::size_t>(sensor)], 0.0);
        }
    }
    // In the middle of the arena nothing is in reach.
    for (double v : readProximity(body({0.0, 0.0}, 0.4), arena)) {
        QCOMPARE(v, 0.0);
    }
}

void TestSensors::proximityRobotInFront_data() {
    QTest::addColumn<int>("sensor");
    QTest::addColumn<double>("gap");     // from the ring to the other body along the line of centres
    QTest::addColumn<double>("lateral"); // offset of the other centre off the ray
    QTest::newRow("sensor 0, 1 cm") << 0 << 0.01 << 0.0;
    QTest::newRow("sensor 2, 3 cm") << 2 << 0.03 << 0.0;
    QTest::newRow("sensor 3, 2 cm, 2 cm off the ray") << 3 << 0.02 << 0.02;
    QTest::newRow("sensor 4, 5 mm, 1 cm off the ray") << 4 << 0.005 << -0.01;
    QTest::newRow("sensor 5, 4.7 cm") << 5 << 0.047 << 0.0;
    QTest::newRow("sensor 7, 4 cm, 3 cm off the ray") << 7 << 0.04 << 0.03;
    QTest::newRow("sensor 1, 6 cm: out of reach") << 1 << 0.06 << 0.0;
    QTest::newRow("sensor 6, 2 cm, 4 cm off the ray: missed") << 6 << 0.02 << 0.04;
}

void TestSensors::proximityRobotInFront() {
    QFETCH(int, sensor);
    QFETCH(double, gap);
    QFETCH(double, lateral);
    const Arena arena = Arena::paperHexagon();
    const RobotBody self = body({0.1, -0.2}, 0.3 * sensor - 1.0);
    const Vec2 u = ProximitySensor::rayDirections()[static_cast<std::size_t>(sensor)].rotated(self.heading);
    const Vec2 side{-u.y, u.x};
    const double along = ProximitySensor::kRingRadius + gap + epuck::kBodyRadius;
    const std::vector<RobotBody> robots = {self, body(self.position + u * along + side * lateral, 2.0)};

    // Ray from the ring point against the other disc: it enters at along - ring - sqrt(r^2 - lateral^2).
    const double r = epuck::kBodyRadius;
    double expected = 0.0;
    if (std::abs(lateral) < r) {
        const double t = along - ProximitySensor::kRingRadius - std::sqrt(r * r - lateral * lateral);
        expected = t <= ProximitySensor::kRayLength ? ProximitySensor::valueAtDistance(t) : 0.0;
    }

    const ProximitySensor proximity(0.0);
    dtf::base::RandomGenerator rng(1);
    ProximitySensor::Readings out{};
    const std::vector<Neighbour> near = neighboursOf(robots, 0);
    proximity.read(self, near, arena, rng, out);
    DTF_VERIFY_NEAR(out[static_cast<std::size_t>(sensor)], expected, 1e-9);
    for (int j = 0; j < 8; ++j) {
        if (ProximitySensor::rayDirections()[static_cast<std::size_t>(j)].rotated(self.heading).dot(u) <=
            0.0) {
            QCOMPARE(out[static_cast<std::size_t>(j)], 0.0); // facing away from the other robot
        }
    }
}

void TestSensors::proximityInSimulation() {
    // Robot 0, heading 0, 5.6 cm below the top wall's inner face: its rays at 101.25 and 56.25 degrees
    // (sensors 2 and 1) reach the wall; robot 1 is seen by robot 2's front ray (sensor 0, 11.25 degrees).
    const double face = kHalfSqrt3 - 0.005;
    const Vec2 r2{-0.3, 0.0};
    const Vec2 r1 = r2 + Vec2::polar(ProximitySensor::kRingRadius + 0.03 + epuck::kBodyRadius,
                                     ProximitySensor::rayDirections()[0].angle() + 0.5);
    Simulation sim(Arena::paperHexagon(), placedRobots({{{0.1, face - 0.056}, 0.0}, {r1, 1.0}, {r2, 0.5}}),
                   standStill());
    sim.step();
    const auto& r = sim.referenceModel(0).proximityReadings();
    for (int j : {1, 2}) {
        const double up = ProximitySensor::rayDirections()[static_cast<std::size_t>(j)].y;
        DTF_VERIFY_NEAR(r[static_cast<std::size_t>(j)],
                        ProximitySensor::valueAtDistance((0.056 - ProximitySensor::kRingRadius * up) / up),
                        1e-9);
    }
    // The ray at 146.25 degrees meets the wall 6.5 cm out, beyond its 5 cm; the others point away.
    for (int j : {0, 3, 4, 5, 6, 7}) {
        QCOMPARE(r[static_cast<std::size_t>(j)], 0.0);
    }
    // RM3's proximity vector: the sum of (reading, reported angle), clipped to length 1.
    Vec2 sum;
    for (int j = 0; j < 8; ++j) {
        sum += ProximitySensor::directions()[static_cast<std::size_t>(j)] * r[static_cast<std::size_t>(j)];
    }
    if (sum.length() > 1.0) {
        sum = sum / sum.length();
    }
    const Vec2 v = sim.referenceModel(0).proximityVector();
    DTF_VERIFY_NEAR(v.x, sum.x, 1e-12);
    DTF_VERIFY_NEAR(v.y, sum.y, 1e-12);
    QVERIFY(v.y > 0.4);

    DTF_VERIFY_NEAR(sim.referenceModel(2).proximityReadings()[0], ProximitySensor::valueAtDistance(0.03),
                    1e-9);
}

void TestSensors::proximityRayStartingInsideABody() {
    // As in the reference's ray queries, a shape is hit only where the ray enters it.
    const Arena arena = Arena::paperHexagon();
    const ProximitySensor proximity(0.0);
    dtf::base::RandomGenerator rng(1);
    const Vec2 ray = ProximitySensor::rayDirections()[0];
    // The ring is 1 mm outside the body, so a robot touching another starts its ray 1 mm inside it: only
    // a gap of more than 1 mm lets the ray straight at it see it.
    for (const auto& [gap, expected] : {std::pair{-0.002, 0.0}, std::pair{0.0, 0.0}, std::pair{0.0009, 0.0},
                                        std::pair{0.0015, ProximitySensor::valueAtDistance(0.0005)}}) {
        const std::vector<RobotBody> robots = {body({0.0, 0.0}, 0.0),
                                               body(ray * (2.0 * epuck::kBodyRadius + gap), 0.0)};
        ProximitySensor::Readings out{};
        proximity.read(robots[0], neighboursOf(robots, 0), arena, rng, out);
        DTF_VERIFY_NEAR(out[0], expected, 1e-9);
    }
    // Nor does a ray that starts beyond a wall's inner face (a robot pushed 2 mm into the wall).
    const Wall& top = arena.walls()[1];
    const RobotBody pressed = body(top.inwardNormal * (top.offset + epuck::kBodyRadius - 0.002),
                                   kPi / 2 - ProximitySensor::rayDirections()[2].angle());
    ProximitySensor::Readings out{};
    proximity.read(pressed, {}, arena, rng, out);
    QCOMPARE(out[2], 0.0);
    // Its neighbour ray, 45 degrees aside, starts 7.5 mm before the face and sees it.
    const double start = 0.033 - ProximitySensor::kRingRadius * std::cos(kPi / 4);
    DTF_VERIFY_NEAR(out[1], ProximitySensor::valueAtDistance(start / std::cos(kPi / 4)), 1e-9);
}

void TestSensors::proximityNoise() {
    const Arena arena = Arena::paperHexagon();
    const RobotBody robot = facingWall(arena, 1, 0, 0.02, 0.0);
    const ProximitySensor proximity(0.05);
    dtf::base::RandomGenerator rng(9);
    const double expected = ProximitySensor::valueAtDistance(0.02);
    int zeros = 0;
    double lo = 1.0, hi = 0.0;
    const int n = 2000;
    for (int k = 0; k < n; ++k) {
        ProximitySensor::Readings r{};
        proximity.read(robot, {}, arena, rng, r);
        QVERIFY(std::abs(r[0] - expected) <= 0.05 + 1e-12);
        lo = std::min(lo, r[0]);
        hi = std::max(hi, r[0]);
        // Sensor 4 (210 deg) faces away from the wall: noise only, clamped at 0.
        QVERIFY(r[4] >= 0.0 && r[4] <= 0.05);
        zeros += r[4] == 0.0;
    }
    QVERIFY(lo < expected - 0.045 && hi > expected + 0.045);
    DTF_VERIFY_NEAR(zeros / double(n), 0.5, 0.05);
}

// --- Range-and-bearing -------------------------------------------------------------------------------

void TestSensors::rabInsideAndOutsideRange() {
    const RobotBody receiver = body({0.1, -0.1}, 0.7);
    struct Sender {
        double distance, bearing;
    };
    const Sender senders[] = {{0.3, kPi / 2}, {0.45, -2.0},   {0.6, 0.3},
                              {0.4999, 1.0},  {0.5001, -1.0}, {0.2, 0.0}};
    std::vector<RobotBody> robots = {receiver};
    for (const Sender& s : senders) {
        robots.push_back(
            body(receiver.position + Vec2::polar(s.distance, receiver.heading + s.bearing), 0.0));
    }
    const RangeAndBearing rab(0.5, 0.0);
    QCOMPARE(rab.range(), 0.5);
    dtf::base::RandomGenerator rng(1);
    std::vector<RabPacket> packets;
    const std::vector<Neighbour> near = neighboursOf(robots, 0);
    rab.receive(receiver, near, rng, packets);
    const int heard[] = {1, 2, 4, 6}; // 0.6 m and 0.5001 m are out of range
    QCOMPARE(packets.size(), std::size_t{4});
    for (std::size_t k = 0; k < packets.size(); ++k) {
        const int sender = heard[k];
        const Sender& s = senders[sender - 1];
        QCOMPARE(packets[k].sender, sender);
        DTF_VERIFY_NEAR(packets[k].rangeCm, s.distance * 100.0 - 7.0, 1e-9);
        DTF_VERIFY_NEAR(packets[k].bearing(), s.bearing, 1e-12);
    }
    DTF_VERIFY_NEAR(packets[0].rangeCm, 23.0, 1e-9);
    DTF_VERIFY_NEAR(packets[1].rangeCm, 38.0, 1e-9);
}

void TestSensors::rabBearingInReceiverFrame_data() {
    QTest::addColumn<double>("heading");
    QTest::addColumn<double>("bearing");
    for (double heading : {0.0, 0.7, -2.5, kPi}) {
        QTest::addRow("left, heading %.2f", heading) << heading << kPi / 2;
        QTest::addRow("right, heading %.2f", heading) << heading << -kPi / 2;
        QTest::addRow("ahead, heading %.2f", heading) << heading << 0.0;
        QTest::addRow("back left, heading %.2f", heading) << heading << 3 * kPi / 4;
    }
}

void TestSensors::rabBearingInReceiverFrame() {
    QFETCH(double, heading);
    QFETCH(double, bearing);
    const RobotBody receiver = body({-0.2, 0.3}, heading);
    // The sender placed by world direction, heading + bearing.
    const Vec2 sender =
        receiver.position + Vec2{std::cos(heading + bearing), std::sin(heading + bearing)} * 0.25;
    const std::vector<RobotBody> robots = {receiver, body(sender, 0.0)};
    std::vector<RabPacket> packets;
    dtf::base::RandomGenerator rng(1);
    const std::vector<Neighbour> near = neighboursOf(robots, 0);
    RangeAndBearing(0.5, 0.0).receive(receiver, near, rng, packets);
    QCOMPARE(packets.size(), std::size_t{1});
    DTF_VERIFY_NEAR(packets[0].bearing(), bearing, 1e-12);
    QVERIFY(packets[0].bearing() >= -kPi && packets[0].bearing() <= kPi);
    DTF_VERIFY_NEAR(packets[0].direction.length(), 1.0, 1e-12);
    DTF_VERIFY_NEAR(packets[0].rangeCm, 18.0, 1e-9);
}

void TestSensors::rabLossRate() {
    const RobotBody receiver = body({0.0, 0.0}, 0.0);
    std::vector<RobotBody> robots = {receiver};
    for (int k = 0; k < 4; ++k) {
        robots.push_back(body(Vec2::polar(0.2 + 0.05 * k, k * kPi / 2), 0.0));
    }
    const std::vector<Neighbour> near = neighboursOf(robots, 0);
    for (double loss : {0.85, 0.5, 0.0, 1.0}) {
        const RangeAndBearing rab(0.5, loss);
        dtf::base::RandomGenerator rng(2024);
        std::vector<RabPacket> packets;
        int perSender[5] = {};
        const int rounds = 5000; // 20,000 packet opportunities
        for (int k = 0; k < rounds; ++k) {
            packets.clear();
            rab.receive(receiver, near, rng, packets);
            for (const RabPacket& p : packets) {
                ++perSender[p.sender];
            }
        }
        const int received = perSender[1] + perSender[2] + perSender[3] + perSender[4];
        const double fraction = received / (4.0 * rounds);
        qInfo("loss probability %.2f: %d of %d packets received (%.4f)", loss, received, 4 * rounds,
              fraction);
        DTF_VERIFY_NEAR(fraction, 1.0 - loss, 0.01);
        for (int s = 1; s <= 4; ++s) {
            DTF_VERIFY_NEAR(perSender[s] / double(rounds), 1.0 - loss, 0.02);
        }
    }
}

void TestSensors::rabInSimulation() {
    // A random walk of 20 robots with the reference's loss (0.85): every packet comes from a robot within
    // 0.5 m at sensing time and in line of sight, with its true range and bearing, and 15 % of those
    // opportunities get through.
    for (double loss : {0.85, 0.0}) {
        SimulationSettings settings;
        settings.seed = 11;
        settings.noise.rabLoss = loss;
        Simulation sim(Arena::paperHexagon(), settings, RandomWalkController::factory());
        long opportunities = 0, received = 0;
        for (int step = 0; step < 300; ++step) {
            const std::vector<Pose> before = sim.poses();
            sim.step();
            for (int i = 0; i < sim.robotCount(); ++i) {
                const ReferenceModel3& rm3 = sim.referenceModel(i);
                const Pose& self = before[static_cast<std::size_t>(i)];
                int inRange = 0;
                std::set<int> visible;
                for (int j = 0; j < sim.robotCount(); ++j) {
                    const Vec2 sender = before[static_cast<std::size_t>(j)].position;
                    const double d = (sender - self.position).length();
                    if (j == i || d > RangeAndBearing::kDefaultRange) {
                        continue;
                    }
                    // Hidden when the line from the sender enters a third body before the receiver's.
                    const Vec2 u = (self.position - sender) / d;
                    bool hidden = false;
                    for (int k = 0; k < sim.robotCount(); ++k) {
                        const Vec2 c = before[static_cast<std::size_t>(k)].position - sender;
                        const double along = c.dot(u), across = std::abs(c.cross(u));
                        const double r = epuck::kBodyRadius;
                        hidden |= k != i && k != j && c.length() > r && across < r &&
                                  along - std::sqrt(r * r - across * across) < d - r && along > 0.0;
                    }
                    if (!hidden) {
                        ++inRange;
                        visible.insert(j);
                    }
                }
                QCOMPARE(rm3.neighbourCount(), static_cast<int>(rm3.packets().size()));
                if (loss == 0.0) {
                    QCOMPARE(rm3.neighbourCount(), inRange);
                }
                std::set<int> senders;
                for (const RabPacket& p : rm3.packets()) {
                    QVERIFY(p.sender != i && senders.insert(p.sender).second);
                    QVERIFY(visible.count(p.sender) == 1);
                    const Vec2 d = before[static_cast<std::size_t>(p.sender)].position - self.position;
                    QVERIFY(d.length() <= 0.5);
                    DTF_VERIFY_NEAR(p.rangeCm, d.length() * 100.0 - 7.0, 1e-9);
                    // The heading and its cosine and sine come from Box2D in single precision.
                    DTF_VERIFY_NEAR(normalizeAngle(p.bearing() - (d.angle() - self.heading)), 0.0, 1e-6);
                }
                opportunities += inRange;
                received += rm3.neighbourCount();
            }
        }
        const double fraction = double(received) / double(opportunities);
        qInfo("simulation, loss %.2f: %ld of %ld packet opportunities received (%.4f)", loss, received,
              opportunities, fraction);
        QVERIFY(opportunities > 15000);
        DTF_VERIFY_NEAR(fraction, 1.0 - loss, 0.01);
    }
}

void TestSensors::rabLineOfSight() {
    // The boards sit 5.2 cm high, below every body's top: a body between two robots blocks their messages,
    // one beside the line does not; with occlusion off (tests only) everything in range is heard.
    const RobotBody receiver = body({0.0, 0.0}, 0.3);
    std::vector<RobotBody> robots = {receiver, body({0.3, 0.0}, 0.0), body({0.15, 0.0}, 1.0)};
    const auto heard = [&](bool occlusion) {
        std::vector<RabPacket> packets;
        dtf::base::RandomGenerator rng(3);
        RangeAndBearing(0.5, 0.0, occlusion).receive(receiver, neighboursOf(robots, 0), rng, packets);
        std::set<int> senders;
        for (const RabPacket& p : packets) {
            senders.insert(p.sender);
        }
        return senders;
    };
    QCOMPARE(heard(true), (std::set<int>{2}));
    QCOMPARE(heard(false), (std::set<int>{1, 2}));
    QVERIFY(RangeAndBearing::occluded(neighboursOf(robots, 0)[0], neighboursOf(robots, 0)));
    // 3.4 cm aside the line still blocks (a disc of 3.5 cm), 3.6 cm aside does not.
    robots[2].position = {0.15, 0.034};
    QCOMPARE(heard(true), (std::set<int>{2}));
    robots[2].position = {0.15, 0.036};
    QCOMPARE(heard(true), (std::set<int>{1, 2}));
    // A body beyond the sender blocks nothing (but is itself hidden by the sender), nor one behind the
    // receiver.
    robots[2].position = {0.4, 0.0};
    QCOMPARE(heard(true), (std::set<int>{1}));
    robots[2].position = {-0.1, 0.0};
    QCOMPARE(heard(true), (std::set<int>{1, 2}));
    // In a row of touching robots each hears only its neighbours: the inner ones hide the rest.
    std::vector<RobotBody> row;
    for (int k = 0; k < 5; ++k) {
        row.push_back(body({0.0701 * k, 0.0}, 0.0));
    }
    std::vector<RabPacket> packets;
    dtf::base::RandomGenerator rng(3);
    RangeAndBearing(0.5, 0.0).receive(row[2], neighboursOf(row, 2), rng, packets);
    std::set<int> senders;
    for (const RabPacket& p : packets) {
        senders.insert(p.sender);
    }
    QCOMPARE(senders, (std::set<int>{1, 3}));
}

void TestSensors::rabMessageBuffer() {
    // Robot 1 straight to the left of robot 0 at 0.3 m: each step adds (1 / (1 + 23), pi / 2) to robot 0's
    // attraction vector, and messages live 10 steps.
    Simulation sim(Arena::paperHexagon(), placedRobots({{{0.0, 0.0}, 0.0}, {{0.0, 0.3}, 0.0}}), standStill());
    for (int k = 1; k <= 15; ++k) {
        sim.step();
        const ReferenceModel3& rm3 = sim.referenceModel(0);
        QCOMPARE(rm3.neighbourCount(), 1);
        QCOMPARE(rm3.packets()[0].sender, 1);
        DTF_VERIFY_NEAR(rm3.packets()[0].rangeCm, 23.0, 1e-6);
        DTF_VERIFY_NEAR(rm3.packets()[0].bearing(), kPi / 2, 1e-6);
        DTF_VERIFY_NEAR(rm3.neighbourAttraction().x, 0.0, 1e-6);
        DTF_VERIFY_NEAR(rm3.neighbourAttraction().y, std::min(k, 10) / 24.0, 1e-6);
    }
    sim.setPose(1, {{0.0, 0.6}, 0.0}); // out of range: the buffer empties one message per step
    for (int k = 1; k <= 11; ++k) {
        sim.step();
        QCOMPARE(sim.referenceModel(0).neighbourCount(), 0);
        DTF_VERIFY_NEAR(sim.referenceModel(0).neighbourAttraction().y, std::max(10 - k, 0) / 24.0, 1e-6);
    }
}

// --- Camera ------------------------------------------------------------------------------------------

void TestSensors::cameraConstants() {
    QCOMPARE(OmnidirectionalCamera::kHeight, 0.122);
    // The reference's ground half-range: camera height x tan(70 deg).
    DTF_VERIFY_NEAR(OmnidirectionalCamera::kHalfRange, 0.122 * std::tan(70.0 * kPi / 180.0), 1e-5);
    QCOMPARE(OmnidirectionalCamera::kMinimumDistance, 0.06);
    // Wall LEDs 2.5 mm in front of the inner faces, which are 5 mm inside the centre line.
    const Arena arena = Arena::paperHexagon();
    for (const WallBlock& b : arena.blocks()) {
        for (const Vec2& led : b.leds) {
            DTF_VERIFY_NEAR(arena.signedDistanceToWalls(led), Arena::kLedInset, 1e-12);
        }
    }
}

void TestSensors::cameraSeesWallColourChangeAt60s() {
    // 15.85 cm below the LEDs of the top wall (blocks 4-7, red then blue), the square reaches the six LEDs
    // at x = +-6.25, +-18.75 and +-31.25 cm (all within 33.5 cm sideways); the top wall's LEDs are 7.5 mm
    // inside its centre line.
    const double ledY = kHalfSqrt3 - 0.0075;
    Simulation sim(Arena::paperHexagon(), placedRobots({{{0.0, 0.7}, 0.3}}), standStill());
    for (int k = 0; k < 650; ++k) {
        const int before = sim.stepsDone();
        sim.step();
        const Colour expected = before < 600 ? Colour::Red : Colour::Blue;
        const Colour other = before < 600 ? Colour::Blue : Colour::Red;
        const ReferenceModel3& rm3 = sim.referenceModel(0);
        QCOMPARE(sim.blockColours()[5], expected);
        QCOMPARE(sim.blockColours()[0], Colour::Green);
        QCOMPARE(rm3.colourBlobCount(expected), 6);
        QCOMPARE(rm3.colourBlobCount(other), 0);
        QCOMPARE(rm3.colourBlobCount(Colour::Green), 0);
        QCOMPARE(static_cast<int>(rm3.blobs().size()), 6);
        if (k == 0 || k == 599 || k == 600) {
            const RobotBody& self = sim.robot(0);
            for (double x : {-0.3125, -0.1875, -0.0625, 0.0625, 0.1875, 0.3125}) {
                const ExpectedBlob e = expectedBlob(self, {x, ledY});
                QVERIFY2(hasBlob(rm3.blobs(), expected, e, 1e-5), qPrintable(QString::number(x)));
            }
        }
    }
}

void TestSensors::cameraSeesGreenBlocksAlways() {
    // 20 cm left of the vertex (1, 0): three LEDs on each of its walls (blocks 0, 1, 22, 23) lie in the
    // square; the fourth ones are 37 cm above and below.
    const Arena arena = Arena::paperHexagon();
    std::vector<Colour> colours(arena.blocks().size());
    const std::vector<RobotBody> robots = {body({0.8, 0.0}, 0.0)};
    const Vec2 upper{-kHalfSqrt3, -0.5}, lower{-kHalfSqrt3, 0.5}; // the walls' inward normals
    for (double t : {0.0, 59.9, 60.0, 119.9}) {
        arena.schedule().coloursAt(t, colours.data(), static_cast<int>(colours.size()));
        const std::vector<CameraBlob> blobs = look(robots, 0, arena, colours);
        QCOMPARE(countColour(blobs, Colour::Green), 6);
        QCOMPARE(static_cast<int>(blobs.size()), 6);
        for (double s : {0.0625, 0.1875, 0.3125}) {
            QVERIFY(hasBlob(blobs, Colour::Green,
                            expectedBlob(robots[0], Vec2{1.0 - 0.5 * s, kHalfSqrt3 * s} + upper * 0.0075),
                            1e-9));
            QVERIFY(hasBlob(blobs, Colour::Green,
                            expectedBlob(robots[0], Vec2{1.0 - 0.5 * s, -kHalfSqrt3 * s} + lower * 0.0075),
                            1e-9));
        }
    }
}

void TestSensors::cameraSeesLitRobot() {
    const Arena arena = Arena::paperHexagon();
    const std::vector<RobotBody> robots = {body({0.0, 0.0}, 0.4, Colour::Cyan),
                                           body({0.2, 0.05}, 2.0, Colour::Magenta)};
    const std::vector<CameraBlob> blobs = look(robots, 0, arena, Colour::Red);
    QCOMPARE(static_cast<int>(blobs.size()), 3); // its own cyan LEDs and the far walls are not seen
    QCOMPARE(countColour(blobs, Colour::Magenta), 3);
    for (const Vec2& led : ledsOf(robots[1])) {
        QVERIFY(hasBlob(blobs, Colour::Magenta, expectedBlob(robots[0], led), 1e-9));
    }
    const std::vector<CameraBlob> back = look(robots, 1, arena, Colour::Red);
    QCOMPARE(countColour(back, Colour::Cyan), 3);
    QCOMPARE(static_cast<int>(back.size()), 3);
}

void TestSensors::cameraDoesNotSeeUnlitRobot() {
    const Arena arena = Arena::paperHexagon();
    const std::vector<RobotBody> robots = {body({0.0, 0.0}, 0.0, Colour::Yellow), body({0.2, 0.0}, 0.0)};
    QCOMPARE(static_cast<int>(look(robots, 0, arena, Colour::Red).size()), 0);
}

void TestSensors::cameraSeesOverRobots() {
    // Robot LEDs (7.65 cm) stand above every body's top (7.6 cm) and the camera looks down on them from
    // 12.2 cm: no robot ever hides another's LEDs, not even one right in between, nor a crowd.
    const Arena arena = Arena::paperHexagon();
    std::vector<RobotBody> robots = {body({0.0, 0.0}, 0.0), body({0.22, 0.0}, kPi, Colour::Magenta),
                                     body({0.1, 0.0}, 0.0), body({0.145, 0.02}, 1.0),
                                     body({0.145, -0.05}, 2.0)};
    QCOMPARE(countColour(look(robots, 0, arena, Colour::Red), Colour::Magenta), 3);
    robots[2].led = Colour::Yellow;
    const std::vector<CameraBlob> blobs = look(robots, 0, arena, Colour::Red);
    QCOMPARE(countColour(blobs, Colour::Yellow), 3);
    QCOMPARE(countColour(blobs, Colour::Magenta), 3);
}

void TestSensors::cameraWallLedsHiddenOnlyNearTheirEnd_data() {
    QTest::addColumn<double>("along");
    QTest::addColumn<double>("aside");
    QTest::addColumn<bool>("hidden");
    // A wall LED 30 cm ahead and 30 cm to the left (42.4 cm), a robot near the line of sight, `along`
    // metres from the camera and `aside` metres to its right. The line is below the bodies' top only
    // beyond 83.6 % of its length (35.5 cm): a robot must be entered there.
    QTest::newRow("on the line, half way: passed over") << 0.20 << 0.0 << false;
    QTest::newRow("on the line at 38 cm: entered at 34.3 cm, still above") << 0.378 << 0.0 << false;
    QTest::newRow("grazing at 41.2 cm: entered at 40.4 cm, below its top") << 0.412 << 0.034 << true;
    QTest::newRow("grazing at 37 cm: entered at 36.2 cm, below its top") << 0.37 << 0.034 << true;
    QTest::newRow("4 cm aside: missed") << 0.40 << 0.04 << false;
}

void TestSensors::cameraWallLedsHiddenOnlyNearTheirEnd() {
    QFETCH(double, along);
    QFETCH(double, aside);
    QFETCH(bool, hidden);
    const Vec2 led{0.3, 0.3};
    const Vec2 u = led / led.length();
    const Vec2 right{u.y, -u.x};
    QCOMPARE(OmnidirectionalCamera::hidesWallLed(u * along + right * aside, led), hidden);
    // The same in a whole capture: the LED of the top wall at x = 6.25 cm, seen from 30 cm below and 30 cm
    // to its left, with that robot placed (walls red).
    const Arena arena = Arena::paperHexagon();
    const Vec2 wallLed{0.0625, kHalfSqrt3 - 0.0075};
    const Vec2 camera = wallLed - led;
    std::vector<RobotBody> robots = {body(camera, 0.0)};
    const ExpectedBlob e = expectedBlob(robots[0], wallLed);
    QVERIFY(hasBlob(look(robots, 0, arena, Colour::Red), Colour::Red, e, 1e-9));
    robots.push_back(body(camera + u * along + right * aside, 0.0));
    QCOMPARE(!hasBlob(look(robots, 0, arena, Colour::Red), Colour::Red, e, 1e-9), hidden);
}

void TestSensors::cameraRange_data() {
    QTest::addColumn<Vec2>("offset");
    QTest::addColumn<int>("expected");
    // Emitter heading 0: its rear LED 3.6 cm behind its centre, the front ones at (+1.8, +-3.12) cm. The
    // camera sees LEDs less than 33.52 cm away along each world axis: a square.
    QTest::newRow("20 cm ahead: all three") << Vec2{0.20, 0.0} << 3;
    QTest::newRow("30 cm: all three (front LEDs at 31.8 cm)") << Vec2{0.30, 0.0} << 3;
    QTest::newRow("33 cm: rear LED only (front at 34.8 cm)") << Vec2{0.33, 0.0} << 1;
    QTest::newRow("37 cm: rear LED at 33.4 cm") << Vec2{0.37, 0.0} << 1;
    QTest::newRow("37.2 cm: rear LED at 33.6 cm") << Vec2{0.372, 0.0} << 0;
    QTest::newRow("diagonal 30 + 30 cm: all three, 40-46 cm away") << Vec2{0.30, 0.30} << 3;
    QTest::newRow("diagonal 32 + 32 cm: rear LED only, 42.6 cm away") << Vec2{0.32, 0.32} << 1;
    QTest::newRow("31 cm left and up: one front LED only") << Vec2{-0.31, 0.31} << 1;
}

void TestSensors::cameraRange() {
    QFETCH(Vec2, offset);
    QFETCH(int, expected);
    const Arena arena = Arena::paperHexagon();
    const std::vector<RobotBody> robots = {body({-0.1, -0.1}, 0.0),
                                           body(Vec2{-0.1, -0.1} + offset, 0.0, Colour::Green)};
    const std::vector<CameraBlob> blobs = look(robots, 0, arena, Colour::Off);
    QCOMPARE(countColour(blobs, Colour::Green), expected);
    for (const Vec2& led : ledsOf(robots[1])) {
        const Vec2 q = led - robots[0].position;
        const bool inSquare = std::abs(q.x) < OmnidirectionalCamera::kHalfRange &&
                              std::abs(q.y) < OmnidirectionalCamera::kHalfRange;
        QCOMPARE(hasBlob(blobs, Colour::Green, expectedBlob(robots[0], led), 1e-9), inSquare);
    }
}

void TestSensors::cameraWallRange() {
    const Arena arena = Arena::paperHexagon();
    const double ledY = kHalfSqrt3 - 0.0075;
    // Below the LED at x = 6.25 cm: within 33.5 cm of the top wall's LEDs it sees the five with
    // |x - 6.25 cm| < 33.5 cm; a millimetre further, none.
    QCOMPARE(static_cast<int>(look({body({0.0625, ledY - 0.3351}, 0.0)}, 0, arena, Colour::Red).size()), 5);
    QCOMPARE(static_cast<int>(look({body({0.0625, ledY - 0.3353}, 0.0)}, 0, arena, Colour::Red).size()), 0);
    // Unlit (off) blocks are never seen.
    QCOMPARE(static_cast<int>(look({body({0.0, 0.7}, 0.0)}, 0, arena, Colour::Off).size()), 0);
}

void TestSensors::cameraDropsCloseBlobs() {
    const Arena arena = Arena::paperHexagon();
    // Touching robots: the emitter's rear LED is 3.4 cm from the observer's camera, its front LEDs 9.3 cm.
    const std::vector<RobotBody> robots = {body({0.0, 0.0}, 0.0), body({0.07, 0.0}, 0.0, Colour::Blue)};
    const std::vector<CameraBlob> blobs = look(robots, 0, arena, Colour::Off);
    QCOMPARE(countColour(blobs, Colour::Blue), 2);
    for (const CameraBlob& b : blobs) {
        QVERIFY(b.distanceCm >= 6.0);
        DTF_VERIFY_NEAR(b.distanceCm, 100.0 * std::hypot(0.088, 0.0312), 1e-9);
    }
}

void TestSensors::cameraSeesControllerLeds() {
    // Controllers set the LEDs; the camera sees them from the next step on, through RM3's per-colour sums.
    Simulation sim(Arena::paperHexagon(), placedRobots({{{0.0, 0.0}, 0.0}, {{0.2, 0.0}, 1.0}}),
                   standStill({Colour::Cyan, Colour::Magenta}));
    QCOMPARE(sim.robot(0).led, Colour::Off);
    sim.step();
    QCOMPARE(sim.robot(0).led, Colour::Cyan);
    QCOMPARE(sim.robot(1).led, Colour::Magenta);
    QCOMPARE(sim.referenceModel(0).colourBlobCount(Colour::Magenta), 0); // sensed before the controllers ran
    sim.step();
    const ReferenceModel3& rm3 = sim.referenceModel(0);
    QCOMPARE(rm3.colourBlobCount(Colour::Magenta), 3);
    QCOMPARE(rm3.colourBlobCount(Colour::Cyan), 0);
    QCOMPARE(sim.referenceModel(1).colourBlobCount(Colour::Cyan), 3);
    Vec2 sum;
    for (const CameraBlob& b : rm3.blobs()) {
        QVERIFY(b.colour != Colour::Off);
        sum += b.direction / (b.distanceCm + 1.0);
    }
    DTF_VERIFY_NEAR(rm3.colourVector(Colour::Magenta).x, sum.x, 1e-12);
    DTF_VERIFY_NEAR(rm3.colourVector(Colour::Magenta).y, sum.y, 1e-12);
    // The magenta robot is straight ahead, about 20 cm away.
    DTF_VERIFY_NEAR(rm3.colourVector(Colour::Magenta).angle(), 0.0, 0.1);
    DTF_VERIFY_NEAR(rm3.colourVector(Colour::Magenta).length(), 3.0 / 21.0, 0.02);
}

void TestSensors::cameraSummaryMatchesBlobs() {
    // In a random walk (yellow and cyan robots, red/green walls): RM3's colour counts and vectors are the
    // sums over the blobs, and keeping the blobs or not changes nothing in the run.
    SimulationSettings withBlobs;
    withBlobs.seed = 5;
    withBlobs.keepCameraBlobs = true;
    SimulationSettings withoutBlobs = withBlobs;
    withoutBlobs.keepCameraBlobs = false;
    Simulation a(Arena::paperHexagon(), withBlobs, RandomWalkController::factory());
    Simulation b(Arena::paperHexagon(), withoutBlobs, RandomWalkController::factory());
    long blobs = 0;
    for (int s = 0; s < 300; ++s) {
        a.step();
        b.step();
        for (int i = 0; i < a.robotCount(); ++i) {
            const ReferenceModel3& ra = a.referenceModel(i);
            const ReferenceModel3& rb = b.referenceModel(i);
            CameraSummary fromRm3, fromRm3b;
            for (int c = 0; c < kColourCount; ++c) {
                fromRm3.count[static_cast<std::size_t>(c)] = ra.colourBlobCount(static_cast<Colour>(c));
                fromRm3.vector[static_cast<std::size_t>(c)] = ra.colourVector(static_cast<Colour>(c));
                fromRm3b.count[static_cast<std::size_t>(c)] = rb.colourBlobCount(static_cast<Colour>(c));
                fromRm3b.vector[static_cast<std::size_t>(c)] = rb.colourVector(static_cast<Colour>(c));
            }
            QVERIFY(summaryDifference(fromRm3, summarise(ra.blobs())) <= 1e-12);
            QVERIFY(summaryDifference(fromRm3, fromRm3b) == 0.0);
            QCOMPARE(fromRm3.count[0], 0); // nothing is seen "off"
            QCOMPARE(static_cast<int>(rb.blobs().size()), 0);
            blobs += static_cast<long>(ra.blobs().size());
        }
        QVERIFY(a.poses() == b.poses());
    }
    QVERIFY2(blobs > 1000, qPrintable(QString::number(blobs)));
}

QTEST_GUILESS_MAIN(TestSensors)
#include "tst_sensors.moc"
