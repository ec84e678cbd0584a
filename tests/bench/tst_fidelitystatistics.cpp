// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The fidelity check's statistics: the swarm's shape of a snapshot by hand, the Kolmogorov-Smirnov distance
// by hand, and the stratified permutation test's size and power on runs whose robots are not independent.
#include "base/RandomGenerator.h"
#include "bench/fidelity/ShapeTest.h"
#include "bench/fidelity/SwarmShape.h"

#include <QTest>

#include <cmath>

using namespace dtf;
using namespace dtf::bench;

namespace {

/// Strata as a clustered simulator gives them: each run has its own offset (robots of one run move
/// together), each robot its own noise; the reference's runs are shifted by `shift`.
std::vector<Stratum> clustered(base::RandomGenerator& rng, double shift, int strata = 15, int ours = 10) {
    std::vector<Stratum> s(static_cast<std::size_t>(strata));
    const auto runOf = [&](double centre) {
        const double offset = centre + rng.normal();
        std::vector<double> v;
        for (int r = 0; r < 20; ++r) {
            v.push_back(offset + 0.3 * rng.normal());
        }
        return v;
    };
    for (Stratum& st : s) {
        const double start = 2.0 * rng.normal(); // what a start does to every run of it
        st.reference.push_back(runOf(start + shift));
        for (int k = 0; k < ours; ++k) {
            st.ours.push_back(runOf(start));
        }
    }
    return s;
}

} // namespace

class TestFidelityStatistics : public QObject {
    Q_OBJECT

private slots:
    void shapeByHand();
    void distanceByHand();
    void quantiles();
    void permutationTestHoldsItsLevel();
    void permutationTestSeesAShift();
    void permutationTestIsReproducible();
};

void TestFidelityStatistics::shapeByHand() {
    const sim::Arena arena = sim::Arena::paperHexagon();
    // Two robots 0.1 m apart at the centre, one against the wall at +y (inner face at 0.861 m), one in the
    // corner at +x (inner vertex at 0.861 / cos 30 = 0.9942 m), which is on black.
    const double inner = arena.innerVertices().front().length();
    const std::vector<sim::Vec2> p = {{-0.05, 0.0}, {0.05, 0.0}, {0.0, 0.861 - 0.036}, {inner - 0.045, 0.0}};
    const SwarmShape s = shapeOf(p, arena);
    QVERIFY(std::abs(inner - 0.861 / std::cos(M_PI / 6.0)) < 1e-3);
    QCOMPARE(s.nearestNeighbour.size(), std::size_t{4});
    QVERIFY(std::abs(s.nearestNeighbour[0] - 0.1) < 1e-12);
    QVERIFY(std::abs(s.nearestNeighbour[1] - 0.1) < 1e-12);
    QVERIFY(std::abs(s.closestPair - 0.1) < 1e-12);
    QVERIFY(std::abs(s.distanceToCentre[2] - 0.825) < 1e-12);
    QVERIFY(std::abs(s.centroid.x - (inner - 0.045) / 4.0) < 1e-12);
    QVERIFY(std::abs(s.centroid.y - 0.825 / 4.0) < 1e-12);
    QCOMPARE(s.onBlack, 0.25);      // only the robot in the corner has |x| >= 0.5
    QCOMPARE(s.touchingWall, 0.50); // the one at the wall, and the one in the corner (it touches two)
    QCOMPARE(s.inCorner, 0.25);
    double spread = 0.0;
    for (const sim::Vec2& q : p) {
        spread += (q - s.centroid).length() / 4.0;
    }
    QVERIFY(std::abs(s.spread - spread) < 1e-12);
}

void TestFidelityStatistics::distanceByHand() {
    QCOMPARE(kolmogorovSmirnovDistance({1, 2, 3}, {1, 2, 3}), 0.0);
    QCOMPARE(kolmogorovSmirnovDistance({1, 2, 3}, {4, 5, 6}), 1.0);
    QCOMPARE(kolmogorovSmirnovDistance({1, 2, 3, 4}, {3, 4, 5, 6}), 0.5);
    // Ties step together: at 1 the functions are 2/3 and 1/3, at 2 both are 1.
    QVERIFY(std::abs(kolmogorovSmirnovDistance({1, 1, 2}, {1, 2, 2}) - 1.0 / 3.0) < 1e-12);
    // Unequal sizes: {0, 10} against {1, 2, 3}: after 3 the functions are 1/2 and 1.
    QCOMPARE(kolmogorovSmirnovDistance({0, 10}, {1, 2, 3}), 0.5);
}

void TestFidelityStatistics::quantiles() {
    // R: quantile(c(1, 2, 3, 4, 10), c(0, 0.1, 0.5, 0.9, 1)) = 1.0 1.4 3.0 7.6 10.0
    const std::vector<double> v = {10, 2, 4, 1, 3};
    QCOMPARE(quantile(v, 0.0), 1.0);
    QVERIFY(std::abs(quantile(v, 0.1) - 1.4) < 1e-12);
    QCOMPARE(quantile(v, 0.5), 3.0);
    QVERIFY(std::abs(quantile(v, 0.9) - 7.6) < 1e-12);
    QCOMPARE(quantile(v, 1.0), 10.0);
}

void TestFidelityStatistics::permutationTestHoldsItsLevel() {
    // Both sides alike: p below 0.05 about 5 % of the time. A test that took the 300 reference values as
    // independent would reject most of these (robots of a run share an offset of sd 1 against their own
    // noise of 0.3); binomial(100, 0.05) exceeds 12 with probability 0.0006.
    base::RandomGenerator rng(7);
    int rejected = 0, naive = 0;
    for (int trial = 0; trial < 100; ++trial) {
        const std::vector<Stratum> s = clustered(rng, 0.0);
        const ShapeTestResult r = stratifiedShapeTest(s, 99, static_cast<std::uint64_t>(trial));
        rejected += r.p < 0.05;
        // The textbook large-sample critical value of D at 5 %: 1.358 sqrt((n + m) / (n m)).
        const double n = 300.0, m = 3000.0;
        naive += r.distance > 1.358 * std::sqrt((n + m) / (n * m));
    }
    qInfo("alike: the permutation test rejected %d of 100 at 5 %%, the independent-values test %d", rejected,
          naive);
    QVERIFY2(rejected <= 12, qPrintable(QString("rejected %1 of 100").arg(rejected)));
    QVERIFY2(naive >= 50,
             qPrintable(QString("the independent-values test rejected only %1 of 100").arg(naive)));
}

void TestFidelityStatistics::permutationTestSeesAShift() {
    // The reference's runs shifted by 2 (twice the run-to-run sd): nearly always seen at 1 %.
    base::RandomGenerator rng(11);
    int rejected = 0;
    for (int trial = 0; trial < 20; ++trial) {
        rejected += stratifiedShapeTest(clustered(rng, 2.0), 199, static_cast<std::uint64_t>(trial)).p < 0.01;
    }
    qInfo("shifted: rejected %d of 20 at 1 %%", rejected);
    QVERIFY2(rejected >= 17, qPrintable(QString("rejected %1 of 20").arg(rejected)));
}

void TestFidelityStatistics::permutationTestIsReproducible() {
    base::RandomGenerator rng(3);
    const std::vector<Stratum> s = clustered(rng, 0.5);
    const ShapeTestResult a = stratifiedShapeTest(s, 199, 42), b = stratifiedShapeTest(s, 199, 42);
    QCOMPARE(a.p, b.p);
    QCOMPARE(a.distance, b.distance);
    QCOMPARE(a.permutations, 199);
    QVERIFY(a.p > 0.0 && a.p <= 1.0);
    QVERIFY(std::abs(a.p * 200.0 - std::round(a.p * 200.0)) < 1e-9); // (1 + k) / (1 + B)
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, stratifiedShapeTest({Stratum{{}, {{1.0}}}}, 9, 1));
}

QTEST_GUILESS_MAIN(TestFidelityStatistics)
#include "tst_fidelitystatistics.moc"
