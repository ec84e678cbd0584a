// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The max-margin step of apprenticeship learning (issue 6) on hand-made feature vectors.
#include "core/learning/MaxMarginStep.h"

#include <QTest>

#include <cmath>

using namespace dtf::core::learning;

class TestLearning : public QObject {
    Q_OBJECT

private slots:
    void oneEarlierPolicy();
    void twoEarlierPolicies();
    void weightsPointTowardsTheExpert();
    void badInput();
};

void TestLearning::oneEarlierPolicy() {
    // mu* = (1, 0) against (-1, 0): the normal is the x axis, the margin the distance, 2.
    const MaxMarginResult r = maxMarginStep(std::vector<double>{1.0, 0.0}, {{-1.0, 0.0}});
    QVERIFY(std::abs(r.weights[0] - 1.0) < 1e-6 && std::abs(r.weights[1]) < 1e-6);
    QVERIFY(std::abs(r.margin - 2.0) < 1e-6);
}

void TestLearning::twoEarlierPolicies() {
    // mu* = (0, 2) against (-1, 0) and (1, 0): the hard-margin separator is y = 1 (its multipliers,
    // 1/2 and 1/4 each, are within the balanced bounds C+ = 3/2, C- = 3/4), so w = (0, 1) and t = 2.
    const MaxMarginResult r = maxMarginStep(std::vector<double>{0.0, 2.0}, {{-1.0, 0.0}, {1.0, 0.0}});
    QVERIFY2(std::abs(r.weights[0]) < 1e-6 && std::abs(r.weights[1] - 1.0) < 1e-6,
             qPrintable(QString("w = (%1, %2)").arg(r.weights[0]).arg(r.weights[1])));
    QVERIFY(std::abs(r.margin - 2.0) < 1e-6);
    QCOMPARE(r.supportVectors, 3);
}

void TestLearning::weightsPointTowardsTheExpert() {
    // 80 features: the expert has ones where the policies have zeros in the first 10.
    std::vector<double> expert(80, 0.5);
    for (int i = 0; i < 10; ++i) {
        expert[static_cast<std::size_t>(i)] = 1.0;
    }
    std::vector<std::vector<double>> policies(3, std::vector<double>(80, 0.5));
    for (int p = 0; p < 3; ++p) {
        for (int i = 0; i < 10; ++i) {
            policies[static_cast<std::size_t>(p)][static_cast<std::size_t>(i)] = 0.1 * p;
        }
    }
    const MaxMarginResult r = maxMarginStep(expert, policies);
    double norm = 0.0;
    for (double v : r.weights) {
        norm += v * v;
    }
    QVERIFY(std::abs(norm - 1.0) < 1e-9);
    for (int i = 0; i < 80; ++i) {
        QVERIFY(i < 10 ? r.weights[static_cast<std::size_t>(i)] > 0.3
                       : std::abs(r.weights[static_cast<std::size_t>(i)]) < 1e-6);
    }
    QVERIFY(r.margin > 0.0);
}

void TestLearning::badInput() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, maxMarginStep(std::vector<double>{1.0}, {}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, maxMarginStep(std::vector<double>{1.0}, {{1.0, 2.0}}));
}

QTEST_GUILESS_MAIN(TestLearning)
#include "tst_learning.moc"
