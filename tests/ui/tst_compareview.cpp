// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Two designs side by side: both replays show the same time after playing, scrubbing and stepping, each
// titled with its run and its L2; the seed applies to both (each the very run core::recordRun makes on
// it); runs of different missions compare; a bad folder is refused with a message naming it, and what
// was shown stays.

#include "core/design/RunFolder.h"
#include "core/evaluation/RecordedRun.h"
#include "ui/compare/CompareView.h"
#include "ui/controller/ControllerView.h"
#include "ui/replay/ReplayView.h"

#include <QApplication>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

using namespace dtf;

namespace {

/// Committed designs of the twelve-missions experiment, read only.
QString run(const char* name) {
    return QStringLiteral(DTF_RUNS_DIR "/") + QLatin1String(name);
}

const char* kSwitched = "EA/2so/design-1";
const char* kSingle = "EA/mo/design-1";

void checkSameTime(const ui::CompareView& v) {
    const double a = v.replay(0)->frameTime(), b = v.replay(1)->frameTime();
    QVERIFY2(std::abs(a - b) < 1e-9, qPrintable(QStringLiteral("%1 s and %2 s").arg(a).arg(b)));
    QVERIFY2(std::abs(a - v.time()) < v.replay(0)->recording().controlStep,
             qPrintable(QStringLiteral("%1 s shown at %2 s").arg(a).arg(v.time())));
}

} // namespace

class TestCompareView : public QObject {
    Q_OBJECT

private slots:
    void bothReplaysShowTheSameTime() {
        ui::CompareView v;
        v.resize(1280, 760);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QVERIFY2(v.setRuns(run(kSwitched), run(kSingle)), qPrintable(v.message()));
        QVERIFY(v.replay(0)->frameCount() > 100 && v.replay(1)->frameCount() > 100);
        checkSameTime(v);
        QCOMPARE(v.replay(0)->frameTime(), 0.0);

        // Played, with the one play button.
        auto* play = v.findChild<QPushButton*>(QStringLiteral("comparePlay"));
        QVERIFY(play != nullptr);
        v.setSpeed(16.0);
        play->click();
        QVERIFY(v.isPlaying());
        QTest::qWait(400);
        play->click();
        QVERIFY(!v.isPlaying());
        QVERIFY2(v.replay(0)->frameTime() > 0.0, qPrintable(QString::number(v.time())));
        checkSameTime(v);

        // Scrubbed: a click on the one slider's groove jumps both there.
        auto* slider = v.findChild<QSlider*>(QStringLiteral("compareSlider"));
        QVERIFY(slider != nullptr);
        QTest::mouseClick(slider, Qt::LeftButton, Qt::NoModifier,
                          QPoint(slider->width() / 2, slider->height() / 2));
        const double half = std::max(v.replay(0)->duration(), v.replay(1)->duration()) / 2;
        QVERIFY2(std::abs(v.time() - half) < half / 10, qPrintable(QString::number(v.time())));
        checkSameTime(v);
        // Stepped, and set.
        const double at = v.replay(0)->frameTime();
        // (the replays' own step buttons are hidden: the one here steps both)
        auto* forward = v.findChild<QPushButton*>(QStringLiteral("compareForward"));
        QVERIFY(forward != nullptr && forward->isVisible());
        forward->click();
        QVERIFY(v.replay(0)->frameTime() > at);
        checkSameTime(v);
        v.setTime(37.3);
        checkSameTime(v);
        QCOMPARE(v.replay(1)->frameTime(), 37.3);
    }

    void eachViewIsTitledWithItsRunAndL2() {
        ui::CompareView v;
        QVERIFY(v.setRuns(run(kSwitched), run(kSingle)));
        const char* names[] = {kSwitched, kSingle};
        for (int k = 0; k < 2; ++k) {
            const core::DesignResult r = core::RunFolder(run(names[k]).toStdString()).result();
            const QString l2 = QString::number(r.score.l2, 'f', 3);
            QVERIFY2(v.replay(k)->title().contains(l2),
                     qPrintable(v.replay(k)->title() + QStringLiteral(" / ") + l2));
            QVERIFY(v.replay(k)->title().contains(QStringLiteral("design-1")));
            QVERIFY(v.runLabel(k).contains(l2));
            // Its controller beside it.
            QCOMPARE(v.controller(k)->automodeText().split('\n').size(), r.controller.switched() ? 2 : 1);
        }
        QVERIFY(v.replay(0)->title() != v.replay(1)->title());
    }

    void theSeedAppliesToBoth() {
        ui::CompareView v;
        v.resize(1280, 760);
        v.show();
        QVERIFY(v.setRuns(run(kSwitched), run(kSingle)));
        auto* seed = v.findChild<QSpinBox*>(QStringLiteral("compareSeed"));
        QVERIFY(seed != nullptr);
        // Typed and entered, as a person does.
        seed->setFocus();
        seed->selectAll();
        QTest::keyClicks(seed, QStringLiteral("17"));
        QTest::keyClick(seed, Qt::Key_Return);
        QCOMPARE(v.seed(), std::uint64_t{17});
        const char* names[] = {kSwitched, kSingle};
        for (int k = 0; k < 2; ++k) {
            const core::RunFolder folder(run(names[k]).toStdString());
            const sim::Recording expected = core::recordRun(folder.mission(), folder.result().controller, 17);
            const sim::Recording& shown = v.replay(k)->recording();
            QCOMPARE(shown.frames.size(), expected.frames.size());
            const auto& a = shown.frames.back().robots;
            const auto& b = expected.frames.back().robots;
            QCOMPARE(a.size(), b.size());
            for (std::size_t i = 0; i < a.size(); ++i) {
                QVERIFY(a[i].x == b[i].x && a[i].y == b[i].y && a[i].state == b[i].state);
            }
        }
        checkSameTime(v);
    }

    void runsOfDifferentMissionsCompare() {
        ui::CompareView v;
        QVERIFY2(v.setRuns(run(kSwitched), run("DE/mo/design-1")), qPrintable(v.message()));
        QVERIFY(v.replay(0)->title().contains(QStringLiteral("EA")));
        QVERIFY(v.replay(1)->title().contains(QStringLiteral("DE")));
        v.setTime(12.0);
        checkSameTime(v);
        QCOMPARE(v.replay(0)->frameTime(), 12.0);
    }

    void aBadFolderIsRefusedWithAMessage() {
        ui::CompareView v;
        QVERIFY(v.setRuns(run(kSwitched), run(kSingle)));
        const QString before = v.replay(1)->title();
        const QString missing = QStringLiteral("/no/such/run/folder");
        QVERIFY(!v.setRuns(run(kSwitched), missing));
        QVERIFY2(v.message().contains(missing) && v.message().contains(QStringLiteral("run B")),
                 qPrintable(v.message()));
        QCOMPARE(v.replay(1)->title(), before);
        // A folder without a finished run in it.
        QTemporaryDir empty;
        QVERIFY(!v.setRuns(empty.path(), run(kSingle)));
        QVERIFY2(v.message().contains(empty.path()) && v.message().contains(QStringLiteral("run A")),
                 qPrintable(v.message()));
        QCOMPARE(v.replay(1)->title(), before);
        QVERIFY(v.replay(0)->frameCount() > 0);
    }
};

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    TestCompareView test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_compareview.moc"
