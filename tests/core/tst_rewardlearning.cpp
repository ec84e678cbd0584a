// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Learning works: at the smoke protocol's budget on mission DE, every learned reward of DTF-MO and
// DTF-2SO puts its largest weight, and most of its positive weight, on the left triangle's features for
// sub-mission 1 (D) and on the right triangle's for sub-mission 2 (E), as the paper's Fig. 4 shows.
// Some 25 s of designs: labelled "slow", so the sanitizer preset, which runs the same code in tst_design,
// leaves it out.
#include "core/design/DemonstrationDesign.h"
#include "core/design/RunFolder.h"
#include "core/experiment/ExperimentProtocol.h"
#include "core/mission/MissionFile.h"
#include "tests/ShippedMissions.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace dtf;
using namespace dtf::core;

using dtf::test::shipped;

namespace {

void runIn(const std::string& folder, const DesignSettings& s, const core::Mission& m, int threads) {
    DemonstrationDesign d = DemonstrationDesign::create(folder, s, m);
    d.setThreads(threads);
    d.run();
}

/// The share of the positive weight of w that lies on features [from, from + 20).
double positiveShare(const std::vector<double>& w, std::size_t from) {
    double in = 0.0, all = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) {
        if (w[i] > 0.0) {
            all += w[i];
            in += (i >= from && i < from + 20) ? w[i] : 0.0;
        }
    }
    return all > 0.0 ? in / all : 0.0;
}
} // namespace

class TestRewardLearning : public QObject {
    Q_OBJECT

private slots:
    void learnedRewardsPointAtTheTriangles_data();
    void learnedRewardsPointAtTheTriangles();
};

void TestRewardLearning::learnedRewardsPointAtTheTriangles_data() {
    QTest::addColumn<QString>("method");
    QTest::newRow("DTF-MO") << "mo";
    QTest::newRow("DTF-2SO") << "2so";
}

void TestRewardLearning::learnedRewardsPointAtTheTriangles() {
    // The smoke protocol's design settings on the real mission DE: D = aggregate in the left triangle
    // (features 40-59), E = in the right one (features 20-39).
    QFETCH(QString, method);
    const auto smoke = *core::ProtocolPreset::named("smoke");
    DesignSettings s;
    s.missionPath = shipped("DE");
    s.method = *methodFromKey(method.toStdString());
    s.budget = smoke.budget;
    QTemporaryDir tmp;
    runIn(tmp.path().toStdString() + "/run", s, core::MissionFile::load(s.missionPath), 0);
    int checked = 0; // weight vectors looked at: the test must not pass on an empty file
    for (const IterationRecord& it : RunFolder(tmp.path().toStdString() + "/run").iterations()) {
        if (it.iteration == 0) {
            continue;
        }
        const int loop = it.loop;
        for (std::size_t k = 0; k < it.weights.size(); ++k) {
            const std::size_t sub = s.method == DesignMethod::TwoSo ? static_cast<std::size_t>(loop - 1) : k;
            const std::vector<double>& w = it.weights[k];
            const std::size_t from = sub == 0 ? 40 : 20;
            const auto top = static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin());
            const double share = positiveShare(w, from);
            qInfo("%s iteration %d, w%zu: largest weight on feature %zu, %.0f %% of the positive weight on "
                  "features %zu-%zu",
                  qPrintable(method), it.iteration, sub + 1, top, 100.0 * share, from, from + 19);
            QVERIFY(top >= from && top < from + 20);
            QVERIFY(share > 0.5);
            ++checked;
        }
    }
    // Every learned iteration has a w per sub-mission: DTF-MO one loop of two, DTF-2SO two loops of one.
    QCOMPARE(checked, 2 * s.budget.iterations);
}

QTEST_GUILESS_MAIN(TestRewardLearning)
#include "tst_rewardlearning.moc"
