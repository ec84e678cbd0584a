// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The statistics of the race against values computed by hand and by R.
#include "core/tuning/Statistics.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace dtf::core;

namespace {
BlockDesign design(int columns, std::vector<std::vector<double>> rows) {
    BlockDesign d;
    d.columns = columns;
    d.rows = static_cast<int>(rows.size());
    for (const auto& r : rows) {
        d.costs.insert(d.costs.end(), r.begin(), r.end());
    }
    return d;
}
} // namespace

class TestStatistics : public QObject {
    Q_OBJECT

private slots:
    void ranksWithTies();
    void friedmanByHand();
    void friedmanWithTies();
    void conoverPostHoc();
    void allTiesDiscardNothing();
    void wilcoxonExact();
    void wilcoxonNormalApproximation();
    void shiftInterval();
    void holmAdjustment();
    void stratifiedSignedRank();
};

void TestStatistics::ranksWithTies() {
    QCOMPARE(ranks(std::vector<double>{3.0, 1.0, 2.0}), (std::vector<double>{3.0, 1.0, 2.0}));
    QCOMPARE(ranks(std::vector<double>{5.0, 1.0, 5.0, 0.0}), (std::vector<double>{3.5, 2.0, 3.5, 1.0}));
    QCOMPARE(ranks(std::vector<double>{2.0, 2.0, 2.0}), (std::vector<double>{2.0, 2.0, 2.0}));
}

void TestStatistics::friedmanByHand() {
    // Rank sums 5, 8, 11 over 4 rows of 3: T = 12 * 18 / 48 = 4.5, p = exp(-4.5 / 2) (chi^2 with 2 df).
    const FriedmanResult f = friedman(design(3, {{1, 2, 3}, {1, 3, 2}, {1, 2, 3}, {2, 1, 3}}));
    QCOMPARE(f.rankSums, (std::vector<double>{5, 8, 11}));
    QVERIFY(std::abs(f.statistic - 4.5) < 1e-12);
    QVERIFY(std::abs(f.pValue - std::exp(-2.25)) < 1e-12);
    QCOMPARE(f.survivors, (std::vector<int>{0, 1, 2})); // p = 0.105 > 0.05: nobody goes
    QCOMPARE(f.criticalDifference, 0.0);
}

void TestStatistics::friedmanWithTies() {
    // One row with a tie: ranks 1.5 1.5 3 and a tie term of 2^3 - 2 = 6 in the denominator.
    const FriedmanResult f = friedman(design(3, {{1, 1, 2}, {1, 2, 3}, {1, 2, 3}}));
    QCOMPARE(f.rankSums, (std::vector<double>{3.5, 5.5, 9}));
    // 12 * ((3.5-6)^2 + (5.5-6)^2 + (9-6)^2) / (3*3*4 - 6/2) = 12 * 15.5 / 33.
    QVERIFY(std::abs(f.statistic - 12.0 * 15.5 / 33.0) < 1e-12);
    QVERIFY(std::abs(f.pValue - std::exp(-f.statistic / 2.0)) < 1e-12);
}

void TestStatistics::conoverPostHoc() {
    // Five rows 1 2 3 and one 2 1 3: R = 7, 11, 18; T = 12 * 62 / 72; A = 84; n A - sum R^2 = 10;
    // D = t(0.975, 10) sqrt(2 * 10 / 10) = 2.2281388519649385 * sqrt(2).
    const FriedmanResult f =
        friedman(design(3, {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {2, 1, 3}}));
    QVERIFY(std::abs(f.statistic - 12.0 * 62.0 / 72.0) < 1e-12);
    QVERIFY(f.pValue < 0.05);
    QVERIFY(std::abs(f.criticalDifference - 2.2281388519649385 * std::sqrt(2.0)) < 1e-9);
    QCOMPARE(f.survivors, (std::vector<int>{0})); // 11 - 7 = 4 > D = 3.151
    // With more rows where the second is close to the first, it survives.
    const FriedmanResult g = friedman(
        design(3, {{1, 2, 3}, {2, 1, 3}, {1, 2, 3}, {2, 1, 3}, {1, 2, 3}, {2, 1, 3}, {1, 2, 3}, {1, 2, 3}}));
    QVERIFY(g.pValue < 0.05);
    QCOMPARE(g.survivors, (std::vector<int>{0, 1}));
}

void TestStatistics::allTiesDiscardNothing() {
    const FriedmanResult f = friedman(design(3, {{1, 1, 1}, {2, 2, 2}}));
    QVERIFY(std::isnan(f.pValue));
    QCOMPARE(f.survivors, (std::vector<int>{0, 1, 2}));
}

void TestStatistics::wilcoxonExact() {
    // R's ?wilcox.test example (Hollander & Wolfe, depression scale): V = 40, one-sided p = 0.01953,
    // so two-sided 0.03906.
    const std::vector<double> x{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
    const std::vector<double> y{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
    const WilcoxonResult w = wilcoxonPaired(x, y);
    QVERIFY(w.exact);
    QCOMPARE(w.statistic, 40.0);
    QVERIFY2(std::abs(w.pValue - 0.0390625) < 1e-9, qPrintable(QString::number(w.pValue, 'g', 10)));
    QVERIFY(w.pseudoMedian > 0.0); // x is larger
    const WilcoxonResult back = wilcoxonPaired(y, x);
    QCOMPARE(back.statistic, 5.0);
    QVERIFY(std::abs(back.pValue - w.pValue) < 1e-12);
    QVERIFY(back.pseudoMedian < 0.0);
}

void TestStatistics::wilcoxonNormalApproximation() {
    // Ties among the differences: R uses the normal approximation with continuity and tie corrections.
    // Worked by hand, as R's wilcox.test.default computes it (R is not installed here): for
    // wilcox.test(c(1,2,3,4,5,6), c(0,0,1,1,2,8), paired = TRUE, exact = FALSE) the differences are
    // 1 2 2 3 3 -2, the ranks of |d| 1, 3, 3, 5.5, 5.5, 3, so V = 18; sigma^2 = 6*7*13/24 - ((3^3 - 3) +
    // (2^3 - 2)) / 48 = 22.125; z = (18 - 10.5 - 0.5) / sigma = 1.48818; two-sided p = 0.1367.
    const WilcoxonResult w =
        wilcoxonPaired(std::vector<double>{1, 2, 3, 4, 5, 6}, std::vector<double>{0, 0, 1, 1, 2, 8});
    QVERIFY(!w.exact);
    QCOMPARE(w.statistic, 18.0);
    QVERIFY2(std::abs(w.pValue - 0.1367026) < 5e-7, qPrintable(QString::number(w.pValue, 'g', 10)));
    // A case with R's own printed output (Sergio Garcia Prado's r-examples, statistical-inference/
    // non-parametric/exercise-07.r): wilcox.test(x1, x2, paired = TRUE, alternative = "less", exact =
    // FALSE) gives V = 21, p-value = 0.898 (0.897957911117213 printed by its pnorm line). Here two-sided:
    // the same z with the continuity correction towards the mean, z = (21 - 14 - 0.5) / sqrt(34.875).
    const std::vector<double> x1{26, 28, 34, 48, 21, 22, 34}, x2{28, 27, 42, 44, 17, 6, 16};
    const WilcoxonResult r = wilcoxonPaired(x1, x2);
    QVERIFY(!r.exact); // |d| = 4 twice
    QCOMPARE(r.statistic, 21.0);
    const double oneSidedLess = 0.897957911117213; // R: pnorm((21 + 0.5 - 14) / sqrt(34.875))
    const double zLess = (21.0 + 0.5 - 14.0) / std::sqrt(34.875);
    QVERIFY(std::abs(0.5 * std::erfc(-zLess / std::sqrt(2.0)) - oneSidedLess) < 1e-12); // the same formula
    const double twoSided = std::erfc((21.0 - 14.0 - 0.5) / std::sqrt(34.875) / std::sqrt(2.0));
    QVERIFY2(std::abs(r.pValue - twoSided) < 1e-12, qPrintable(QString::number(r.pValue, 'g', 12)));
    QVERIFY2(std::abs(r.pValue - 0.2710413) < 1e-7, qPrintable(QString::number(r.pValue, 'g', 12)));
}

void TestStatistics::shiftInterval() {
    // The Hodges-Lehmann interval as R's wilcox.test(conf.int = TRUE) takes it in the exact case: with n
    // pairs, qu = qsignrank(0.025, n) (at least 1) and the interval from the qu-th smallest to the qu-th
    // largest Walsh average. n = 6, differences 1..6: P(V <= 0) = 1/64 < 0.025 <= P(V <= 1) = 2/64, so
    // qu = 1: the whole range, at 1 - 2/64 confidence.
    const std::vector<double> six{1, 2, 3, 4, 5, 6}, zero(6, 0.0);
    const WilcoxonResult a = wilcoxonPaired(six, zero);
    QCOMPARE(a.shiftLow, 1.0);
    QCOMPARE(a.shiftHigh, 6.0);
    QCOMPARE(a.confidence, 1.0 - 2.0 / 64.0);
    QCOMPARE(a.pseudoMedian, 3.5);
    // R's depression example, n = 9: P(V <= 5) = 10/512 < 0.025 <= P(V <= 6) = 14/512, so qu = 6 and the
    // interval is the 6th and the 40th of the 45 Walsh averages, at 1 - 20/512 confidence.
    const std::vector<double> x{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
    const std::vector<double> y{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
    std::vector<double> walsh;
    for (std::size_t i = 0; i < x.size(); ++i) {
        for (std::size_t j = i; j < x.size(); ++j) {
            walsh.push_back(0.5 * ((x[i] - y[i]) + (x[j] - y[j])));
        }
    }
    std::sort(walsh.begin(), walsh.end());
    QCOMPARE(walsh.size(), std::size_t{45});
    const WilcoxonResult w = wilcoxonPaired(x, y);
    QCOMPARE(w.shiftLow, walsh[5]);
    QCOMPARE(w.shiftHigh, walsh[39]);
    QCOMPARE(w.confidence, 1.0 - 20.0 / 512.0);
    QVERIFY(w.shiftLow < w.pseudoMedian && w.pseudoMedian < w.shiftHigh);
    // The other way round, the interval of the opposite shift.
    const WilcoxonResult back = wilcoxonPaired(y, x);
    QCOMPARE(back.shiftLow, -w.shiftHigh);
    QCOMPARE(back.shiftHigh, -w.shiftLow);
    // Ten pairs, the protocol's designs: qu = 9 (P(V <= 8) = 25/1024 < 0.025 <= P(V <= 9) = 33/1024).
    std::vector<double> ten(10), none(10, 0.0);
    for (int i = 0; i < 10; ++i) {
        ten[static_cast<std::size_t>(i)] = i + 1.0;
    }
    const WilcoxonResult t = wilcoxonPaired(ten, none);
    QCOMPARE(t.shiftLow, 3.0);  // the 9th of the 55 Walsh averages (i + j) / 2 of 1..10
    QCOMPARE(t.shiftHigh, 8.0); // the 47th
    QCOMPARE(t.confidence, 1.0 - 50.0 / 1024.0);
}

void TestStatistics::stratifiedSignedRank() {
    // One stratum: the normal approximation of the paired test, the same p (the tie example above).
    const std::vector<std::vector<double>> one{{1, 2, 2, 3, 3, -2}};
    const StratifiedSignedRankResult a = signedRankStratified(one);
    QCOMPARE(a.statistic, 18.0);
    QCOMPARE(a.expected, 10.5);
    QCOMPARE(a.pairs, std::size_t{6});
    QVERIFY2(std::abs(a.pValue - 0.1367026) < 5e-7, qPrintable(QString::number(a.pValue, 'g', 10)));
    // Two strata of five positive differences each: V = 15 + 15 against 7.5 + 7.5, variance 2 * 5 * 6 * 11
    // / 24 = 27.5, z = (30 - 15 - 0.5) / sqrt(27.5), two-sided p = 0.0056916.
    std::vector<std::vector<double>> two{{0.1, 0.2, 0.3, 0.4, 0.5}, {1, 2, 3, 4, 5}};
    const StratifiedSignedRankResult b = signedRankStratified(two);
    QCOMPARE(b.statistic, 30.0);
    QVERIFY2(std::abs(b.pValue - 0.0056916) < 5e-7, qPrintable(QString::number(b.pValue, 'g', 10)));
    // Each stratum ranked on its own: scaling one changes nothing, where ranking all together would let
    // the larger stratum's signs decide. Here the small stratum turns negative: pooled, its ranks are the
    // five smallest (V = 40 of 55, exact p 0.2324); stratified, the strata cancel (V = 15 against 15, p 1).
    for (double& d : two[0]) {
        d = -d;
    }
    const StratifiedSignedRankResult c = signedRankStratified(two);
    QCOMPARE(c.statistic, 15.0);
    QCOMPARE(c.pValue, 1.0);
    std::vector<double> pooled = two[0];
    pooled.insert(pooled.end(), two[1].begin(), two[1].end());
    const WilcoxonResult all = wilcoxonPaired(pooled, std::vector<double>(pooled.size(), 0.0));
    QCOMPARE(all.statistic, 40.0);
    QVERIFY2(std::abs(all.pValue - 0.232421875) < 1e-9, qPrintable(QString::number(all.pValue, 'g', 10)));
    for (double& d : two[1]) {
        d *= 1000.0;
    }
    QCOMPARE(signedRankStratified(two).pValue, c.pValue);
}

void TestStatistics::holmAdjustment() {
    // R: p.adjust(c(0.01, 0.04, 0.03, 0.005), "holm") is 0.03 0.06 0.06 0.02.
    const std::vector<double> p{0.01, 0.04, 0.03, 0.005};
    const std::vector<double> h = holmAdjusted(p);
    const std::vector<double> expected{0.03, 0.06, 0.06, 0.02};
    for (std::size_t i = 0; i < p.size(); ++i) {
        QVERIFY2(std::abs(h[i] - expected[i]) < 1e-12, qPrintable(QString::number(h[i])));
    }
    // Capped at 1, and one p alone is itself.
    QCOMPARE(holmAdjusted(std::vector<double>{0.6, 0.7})[0], 1.0);
    QCOMPARE(holmAdjusted(std::vector<double>{0.2})[0], 0.2);
    QVERIFY(holmAdjusted(std::vector<double>{}).empty());
}

QTEST_GUILESS_MAIN(TestStatistics)
#include "tst_statistics.moc"
