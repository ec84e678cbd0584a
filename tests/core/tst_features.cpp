// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The feature map phi, against hand-computed values, and on the shipped demonstrations.
#include "core/evaluation/Evaluation.h"
#include "core/features/FeatureMap.h"
#include "core/mission/MissionFile.h"

#include <QTest>

#include <cmath>
#include <cstdio>

using namespace dtf;
using core::FeatureMap;
using sim::FloorPatch;
using sim::Vec2;

#ifndef DTF_MISSIONS_DIR
#error "DTF_MISSIONS_DIR must name the shipped missions folder"
#endif

namespace {
const double kSqrt3 = std::sqrt(3.0);

double expected(double distance) {
    return std::pow(10.0, -2.0 * distance / kSqrt3);
}

/// 20 robots far from everything but the first one (to test one value at a time).
std::vector<Vec2> oneRobotAt(Vec2 p) {
    std::vector<Vec2> r(20, Vec2{50.0, 50.0});
    for (int i = 1; i < 20; ++i) {
        r[static_cast<std::size_t>(i)] = {50.0 + i, 50.0};
    }
    r[0] = p;
    return r;
}

const std::vector<FloorPatch>& paperPatches() {
    static const std::vector<FloorPatch> p = sim::Arena::paperHexagon().patches();
    return p;
}
} // namespace

class TestFeatures : public QObject {
    Q_OBJECT

private slots:
    void transformValues();
    void insideAPatchGivesOne();
    void knownDistances_data();
    void knownDistances();
    void orderAndSorting();
    void nearestPeers();
    void labels();
    void shippedSubMissionsAreDistinct();
};

void TestFeatures::transformValues() {
    QCOMPARE(FeatureMap::transform(0.0), 1.0);
    QVERIFY(std::abs(FeatureMap::transform(kSqrt3) - 0.01) < 1e-15);
    QVERIFY(std::abs(FeatureMap::transform(kSqrt3 / 2) - 0.1) < 1e-15);
    QCOMPARE(FeatureMap::kArenaWidth, kSqrt3);
}

void TestFeatures::insideAPatchGivesOne() {
    // The centre is inside the disc; (0.8, 0) is in the right triangle; (-0.8, 0.05) in the left one.
    for (const auto& [p, block] :
         std::vector<std::pair<Vec2, int>>{{{0.0, 0.0}, 0}, {{0.8, 0.0}, 1}, {{-0.8, 0.05}, 2}}) {
        const std::vector<double> phi = FeatureMap::of(oneRobotAt(p), paperPatches());
        QCOMPARE(phi.size(), std::size_t{80});
        QCOMPARE(phi[static_cast<std::size_t>(20 * block)], 1.0); // the largest of the block comes first
    }
}

void TestFeatures::knownDistances_data() {
    QTest::addColumn<Vec2>("position");
    QTest::addColumn<int>("block");
    QTest::addColumn<double>("distance");
    // The disc (r = 0.65 at the origin): along any direction.
    QTest::newRow("disc, 0.2 m out") << Vec2{0.0, 0.85} << 0 << 0.2;
    QTest::newRow("disc, diagonal") << Vec2::polar(0.75, 2.0) << 0 << 0.1;
    // The right triangle (0.5, -h)-(1, 0)-(0.5, h): its left edge is x = 0.5.
    QTest::newRow("right triangle from the centre") << Vec2{0.0, 0.0} << 1 << 0.5;
    QTest::newRow("right triangle from (0.2, 0.3)") << Vec2{0.2, 0.3} << 1 << 0.3;
    // Beyond its top vertex (0.5, h): the distance to that vertex.
    QTest::newRow("right triangle, to a vertex")
        << Vec2{0.3, 0.866025403784 + 0.1} << 1 << std::hypot(0.2, 0.1 + 0.866025403784 - std::sqrt(3.0) / 2);
    QTest::newRow("left triangle from (0.1, -0.2)") << Vec2{0.1, -0.2} << 2 << 0.6;
}

void TestFeatures::knownDistances() {
    QFETCH(Vec2, position);
    QFETCH(int, block);
    QFETCH(double, distance);
    const std::vector<double> phi = FeatureMap::of(oneRobotAt(position), paperPatches());
    // The robot is the nearest of the 20 to every patch, so its value heads the block.
    const double got = phi[static_cast<std::size_t>(20 * block)];
    QVERIFY2(std::abs(got - expected(distance)) < 1e-9,
             qPrintable(QString("%1, expected %2").arg(got, 0, 'g', 17).arg(expected(distance), 0, 'g', 17)));
}

void TestFeatures::orderAndSorting() {
    // Robots spread over the arena: each block of 20 is sorted in decreasing order, and the blocks come
    // in patch order (disc, right triangle, left triangle) and then the nearest peers.
    std::vector<Vec2> robots;
    for (int i = 0; i < 20; ++i) {
        robots.push_back(Vec2::polar(0.05 + 0.04 * i, 0.7 * i));
    }
    const std::vector<double> phi = FeatureMap::of(robots, paperPatches());
    QCOMPARE(phi.size(), std::size_t{80});
    for (int b = 0; b < 4; ++b) {
        for (int i = 1; i < 20; ++i) {
            QVERIFY(phi[static_cast<std::size_t>(20 * b + i - 1)] >=
                    phi[static_cast<std::size_t>(20 * b + i)]);
        }
    }
    for (int b = 0; b < 3; ++b) {
        std::vector<double> block;
        for (const Vec2& p : robots) {
            block.push_back(expected(paperPatches()[static_cast<std::size_t>(b)].distance(p)));
        }
        std::sort(block.rbegin(), block.rend());
        for (int i = 0; i < 20; ++i) {
            QCOMPARE(phi[static_cast<std::size_t>(20 * b + i)], block[static_cast<std::size_t>(i)]);
        }
    }
    for (double v : phi) {
        QVERIFY(v > 0.0 && v <= 1.0);
    }
}

void TestFeatures::nearestPeers() {
    // Ten pairs 0.1 m apart (each robot's nearest peer is its partner), the pairs 1 m from one another,
    // except one pair 0.3 m apart.
    std::vector<Vec2> robots;
    for (int k = 0; k < 10; ++k) {
        const double gap = k == 9 ? 0.3 : 0.1;
        robots.push_back({static_cast<double>(k), 0.0});
        robots.push_back({static_cast<double>(k), gap});
    }
    const std::vector<double> phi = FeatureMap::of(robots, paperPatches());
    for (int i = 0; i < 18; ++i) {
        QVERIFY(std::abs(phi[static_cast<std::size_t>(60 + i)] - expected(0.1)) < 1e-12);
    }
    QVERIFY(std::abs(phi[78] - expected(0.3)) < 1e-12);
    QVERIFY(std::abs(phi[79] - expected(0.3)) < 1e-12);
}

void TestFeatures::labels() {
    const std::vector<std::string> l = FeatureMap::labels(paperPatches(), 20);
    QCOMPARE(l.size(), std::size_t{80});
    QCOMPARE(l[0], std::string("white disc 1"));
    QCOMPARE(l[20], std::string("right triangle 1"));
    QCOMPARE(l[59], std::string("left triangle 20"));
    QCOMPARE(l[79], std::string("nearest peer 20"));
}

void TestFeatures::shippedSubMissionsAreDistinct() {
    // mu* of each shipped sub-mission: d = 0 against itself, clearly more (over 1) against every other.
    // (Single demonstrations may stray: one of the public B ones, robots crowding the left corner, lies
    // nearer D's mean than B's.)
    const char* labels[] = {"A", "B", "C", "D", "E"};
    std::vector<core::Mission> missions;
    std::vector<std::vector<double>> targets;
    for (const char* l : labels) {
        missions.push_back(core::MissionFile::load(std::string(DTF_MISSIONS_DIR) + "/" + l + ".json"));
        QCOMPARE(missions.back().subMissions.size(), std::size_t{1});
        QCOMPARE(missions.back().subMissions[0].label, std::string(l));
        QCOMPARE(missions.back().subMissions[0].demonstrations.size(), std::size_t{5});
        targets.push_back(core::demonstrationMean(missions.back(), missions.back().subMissions[0]));
    }
    std::printf("d(mu*_row, mu*_column) of the shipped sub-missions:\n     ");
    for (const char* l : labels) {
        std::printf("%8s", l);
    }
    std::printf("\n");
    for (std::size_t i = 0; i < 5; ++i) {
        std::printf("%5s", labels[i]);
        for (std::size_t j = 0; j < 5; ++j) {
            const double d = core::featureDistance(targets[i], targets[j]);
            std::printf("%8.3f", d);
            if (i == j) {
                QCOMPARE(d, 0.0);
            } else {
                QVERIFY2(d > 1.0,
                         qPrintable(QString("%1 against %2: %3").arg(labels[i]).arg(labels[j]).arg(d)));
            }
        }
        std::printf("\n");
    }
}

QTEST_GUILESS_MAIN(TestFeatures)
#include "tst_features.moc"
