// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The max-margin step of apprenticeship learning on hand-made feature vectors.
#include "core/learning/ApprenticeshipLearning.h"
#include "core/learning/MaxMarginStep.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace dtf::core;
namespace sim = dtf::sim;

class TestLearning : public QObject {
    Q_OBJECT

private slots:
    void oneEarlierPolicy();
    void twoEarlierPolicies();
    void weightsPointTowardsTheExpert();
    void badInput();
    void expertInsideTheHullOfThePolicies();
    void loopOnAToyProblem();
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

void TestLearning::expertInsideTheHullOfThePolicies() {
    // Not separable: mu* = (0.1, 0.1) lies inside the hull of the four earlier mu. No w can put mu* above
    // all of them, so the soft-margin SVM's w (still of unit length, finite) has a margin t <= 0: the
    // apprenticeship loop's "t small enough" then holds, as it should when the policies already surround
    // the expert.
    const std::vector<std::vector<double>> policies{{1.0, 0.0}, {-1.0, 0.2}, {0.0, 1.0}, {0.1, -1.0}};
    const MaxMarginResult r = maxMarginStep(std::vector<double>{0.1, 0.1}, policies);
    QCOMPARE(r.weights.size(), std::size_t{2});
    QVERIFY(std::isfinite(r.weights[0]) && std::isfinite(r.weights[1]));
    QVERIFY(std::abs(std::hypot(r.weights[0], r.weights[1]) - 1.0) < 1e-9);
    QVERIFY2(r.margin <= 1e-12, qPrintable(QString::number(r.margin)));
    // The margin is what its definition says: the smallest w . (mu* - mu_i).
    double smallest = 1e300;
    for (const auto& mu : policies) {
        smallest = std::min(smallest, r.weights[0] * (0.1 - mu[0]) + r.weights[1] * (0.1 - mu[1]));
    }
    QVERIFY(std::abs(r.margin - smallest) < 1e-12);
    // Every point a support vector or inside the soft margin: all five take part.
    QCOMPARE(r.supportVectors, 5);
}

void TestLearning::badInput() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, maxMarginStep(std::vector<double>{1.0}, {}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, maxMarginStep(std::vector<double>{1.0}, {{1.0, 2.0}}));
}

void TestLearning::loopOnAToyProblem() {
    // A toy world where a controller stands for a feature vector (two sub-missions of 3 features): the
    // machine's exploration parameter is its index among the vectors the toy designer made, and the
    // designer steps from the last one a fixed distance along the learned w (and a little aside). The loop
    // must add one mu per iteration, learn w that changes, and return the controller of least L2.
    const std::vector<std::vector<double>> expert{{1.0, 0.0, 0.5}, {0.0, 1.0, 0.5}};
    std::vector<std::vector<std::vector<double>>> made;
    const auto encode = [&made](const std::vector<std::vector<double>>& v) {
        made.push_back(v);
        sim::StateMachine m;
        m.states.emplace_back();
        m.states[0].behaviour.type = sim::BehaviourType::Exploration;
        m.states[0].behaviour.randomWalkSteps = static_cast<int>(made.size()) - 1;
        return m;
    };
    const auto decode = [&made](const sim::StateMachine& m) {
        return made.at(static_cast<std::size_t>(m.states.at(0).behaviour.randomWalkSteps));
    };
    std::vector<std::vector<double>> last{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    int designs = 0;
    ApprenticeshipLearning loop(
        expert, [&](const sim::StateMachine& c) { return decode(c); },
        [&](const std::vector<std::vector<double>>& w, int iteration) {
            ++designs;
            [&] { QCOMPARE(iteration, designs); }();
            for (std::size_t k = 0; k < 2; ++k) {
                for (std::size_t i = 0; i < 3; ++i) {
                    last[k][i] += 0.3 * w[k][i];
                }
                last[k][static_cast<std::size_t>(iteration) % 3] += 0.05; // off the line, as real designs are
            }
            return encode(last);
        });
    std::vector<int> seen;
    const std::vector<LearningIteration> history =
        loop.run(encode(last), 5, [&](const LearningIteration& it) { seen.push_back(it.iteration); });
    QCOMPARE(history.size(), std::size_t{6});
    QCOMPARE(seen, (std::vector<int>{0, 1, 2, 3, 4, 5}));
    QCOMPARE(designs, 5);
    QVERIFY(history[0].weights.empty());
    for (std::size_t i = 1; i < history.size(); ++i) {
        QCOMPARE(history[i].weights.size(), std::size_t{2});
        QCOMPARE(history[i].margins.size(), std::size_t{2});
        QVERIFY(std::abs(history[i].l2 - std::hypot(history[i].distances[0], history[i].distances[1])) <
                1e-12);
    }
    // w changes from one iteration to the next, as new policies join the history.
    double change = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
        change += std::abs(history[2].weights[0][i] - history[1].weights[0][i]);
    }
    QVERIFY(change > 1e-6);
    // Walking along w brings the toy controller nearer the demonstrations at first.
    QVERIFY(history[1].l2 < history[0].l2);
    const LearningIteration& b = ApprenticeshipLearning::best(history);
    for (const LearningIteration& h : history) {
        QVERIFY(b.l2 <= h.l2);
    }
}

QTEST_GUILESS_MAIN(TestLearning)
#include "tst_learning.moc"
