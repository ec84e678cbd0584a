// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The run panel drives real designs off the GUI thread: a smoke design finishes, is listed and opens; a
// cancel stops at the next race step and leaves a run that resumes, whose time left follows its own pace;
// the GUI thread never freezes while a design runs; the figures of an experiment show in the window. The run
// list: one current run for everything, filtered and sorted (numbers as numbers), deleted (never a running
// or queued one), two compared, refreshed without reading unchanged runs again. The form comes back as last
// used, says how long a design is expected to take and asks before one over an hour; runs interrupted by
// closing are offered again; a finished run is scored on more seeds in the background, as dtf evaluate
// scores it.

#include "base/Duration.h"
#include "base/FolderLock.h"
#include "core/control/FsmString.h"
#include "core/design/DemonstrationDesign.h"
#include "core/design/RunFolder.h"
#include "core/evaluation/Evaluation.h"
#include "core/experiment/ExperimentProtocol.h"
#include "core/features/FeatureMap.h"
#include "core/mission/MissionFile.h"
#include "core/mission/MissionIdentity.h"
#include "tests/ShippedMissions.h"
#include "ui/MainWindow.h"
#include "ui/compare/CompareView.h"
#include "ui/controller/ControllerView.h"
#include "ui/document/MissionDocument.h"
#include "ui/editor/MoveRobots.h"
#include "ui/plots/ConvergencePlot.h"
#include "ui/plots/FigureBrowser.h"
#include "ui/plots/L2BoxPlot.h"
#include "ui/plots/NotchedBoxPlot.h"
#include "ui/plots/SeedStripPlot.h"
#include "ui/replay/ReplayView.h"
#include "ui/runs/DesignSettingsForm.h"
#include "ui/runs/EvaluationPanel.h"
#include "ui/runs/RunList.h"
#include "ui/runs/RunPanel.h"
#include "ui/runs/RunSummary.h"
#include "ui/runs/SeedScores.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <filesystem>
#include <fstream>

using namespace dtf;
using core::DesignMethod;
using core::DesignSettings;

namespace {

using dtf::test::shortDE;

DesignSettings smoke(int iterations, long long budget, int raceIterations) {
    DesignSettings s;
    s.method = DesignMethod::Mo;
    s.budget = {iterations, budget, raceIterations, 2, 2};
    s.seed = 3;
    return s;
}

/// The largest delay of a 5-ms timer on the GUI thread while it runs: how long the event loop stalled.
class LatencyProbe : public QObject {
public:
    LatencyProbe() {
        timer_.setInterval(5);
        timer_.setTimerType(Qt::PreciseTimer);
        connect(&timer_, &QTimer::timeout, this, [this] {
            const qint64 now = clock_.nsecsElapsed();
            if (last_ > 0) {
                worst_ = std::max(worst_, (now - last_) / 1'000'000.0 - 5.0);
            }
            last_ = now;
        });
        clock_.start();
        timer_.start();
    }
    double worstMs() const { return worst_; }

private:
    QTimer timer_;
    QElapsedTimer clock_;
    qint64 last_ = 0;
    double worst_ = 0.0;
};

/// The twelve-mission experiment's designs, as committed (read only: copied where a test changes them).
const QString kCommitted = QStringLiteral(DTF_MISSIONS_DIR "/../bench/results/twelve-missions/runs");

/// Copies committed designs ("EA/mo/design-1", ...) under `root`, keeping their relative paths; returns
/// their new folders.
QStringList copyCommitted(const QString& root, const QStringList& designs) {
    QStringList out;
    for (const QString& d : designs) {
        const QString to = QDir(root).filePath(d);
        std::filesystem::create_directories(std::filesystem::path(to.toStdString()).parent_path());
        std::filesystem::copy(QDir(kCommitted).filePath(d).toStdString(), to.toStdString(),
                              std::filesystem::copy_options::recursive);
        out << QDir(to).absolutePath();
    }
    return out;
}

QTreeWidgetItem* rowOf(ui::RunList* list, const QString& folder) {
    for (int i = 0; i < list->topLevelItemCount(); ++i) {
        if (list->topLevelItem(i)->data(0, Qt::UserRole + 1).toString() == folder) {
            return list->topLevelItem(i);
        }
    }
    return nullptr;
}

/// A click on a run's row, as the user makes it (with Ctrl: added to the selection).
bool clickRow(ui::RunList* list, const QString& folder, Qt::KeyboardModifiers mods = {}) {
    QTreeWidgetItem* item = rowOf(list, folder);
    if (item == nullptr) {
        return false;
    }
    list->scrollToItem(item);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, mods, list->visualItemRect(item).center());
    return true;
}

void clickHeader(ui::RunList* list, int column) {
    QHeaderView* h = list->header();
    QTest::mouseClick(
        h->viewport(), Qt::LeftButton, {},
        QPoint(h->sectionViewportPosition(column) + h->sectionSize(column) / 2, h->height() / 2));
}

QPushButton* button(QWidget* w, const QString& text) {
    for (QPushButton* b : w->findChildren<QPushButton*>()) {
        if (b->text() == text) {
            return b;
        }
    }
    return nullptr;
}

/// "1,234 of 5,678 experiments" in a progress line: (1234, 5678), or (-1, -1).
std::pair<long long, long long> experimentsIn(const QString& line) {
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("([0-9][0-9,. ]*) of ([0-9][0-9,. ]*) experiments")).match(line);
    if (!m.hasMatch()) {
        return {-1, -1};
    }
    const auto number = [](QString t) {
        return t.remove(QRegularExpression(QStringLiteral("[^0-9]"))).toLongLong();
    };
    return {number(m.captured(1)), number(m.captured(2))};
}

struct Studio {
    QTemporaryDir dir;
    std::unique_ptr<ui::MainWindow> window;
    Studio() {
        const QString file = dir.filePath(QStringLiteral("DE.json"));
        core::MissionFile::save(shortDE(), file.toStdString());
        window = std::make_unique<ui::MainWindow>(QStringLiteral(DTF_MISSIONS_DIR));
        window->setPrompts(
            [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Yes; },
            [](const QString&, const QString&) {});
        window->resize(1280, 820);
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        QVERIFY(window->openFile(file));
        panel()->setRunsRoot(dir.filePath(QStringLiteral("runs")));
        panel()->setThreads(2);
        window->showTab(1);
    }
    ui::RunPanel* panel() const { return window->runPanel(); }
};

} // namespace

class TestRunPanel : public QObject {
    Q_OBJECT

private slots:
    void init() { QSettings().clear(); }

    void smokeDesignFinishesIsListedAndOpens() {
        Studio s;
        s.panel()->setSettings(smoke(2, 60, 1));
        QSignalSpy finished(s.panel(), &ui::RunPanel::runFinished);
        LatencyProbe probe;
        QStringList seen; // progress lines as the user sees them
        QTimer watch;
        connect(&watch, &QTimer::timeout, [&] { seen << s.panel()->progressText(); });
        watch.start(20);
        const QString folder = s.panel()->start();
        QVERIFY2(!folder.isEmpty(), qPrintable(s.panel()->message()));
        QCOMPARE(s.panel()->runList()->state(folder), QStringLiteral("running"));
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 120000);
        const double stall = probe.worstMs();
        QCOMPARE(finished[0][0].toString(), folder);
        QVERIFY(finished[0][1].toBool());
        // The GUI thread never froze while the design ran. A generous bound: a test must not
        // fail because a shared or sanitized machine is slow; how long the stalls are is a measurement,
        // printed here and to be tracked by a benchmark, not asserted.
        QVERIFY2(stall < 1000.0, qPrintable(QString::number(stall)));
        qInfo("largest event-loop stall during the design: %.1f ms", stall);
        // Progress showed the iteration, the race step and the experiments of the budget.
        QVERIFY2(std::any_of(seen.begin(), seen.end(),
                             [](const QString& t) {
                                 return t.contains(QStringLiteral("iteration 1 of 2")) &&
                                        t.contains(QStringLiteral("race step")) &&
                                        t.contains(QStringLiteral("experiments"));
                             }),
                 qPrintable(seen.join('\n')));
        QCOMPARE(s.panel()->progressBar()->value(), 1000);
        // Listed as finished, opened: the score and the kept controller; the convergence of its 3 iterations.
        QCOMPARE(s.panel()->runList()->state(folder), QStringLiteral("finished"));
        QVERIFY(QFile::exists(folder + QStringLiteral("/result.json")));
        QVERIFY2(s.panel()->resultText().contains(QStringLiteral("Score on 2 fresh seeds: L2")),
                 qPrintable(s.panel()->resultText()));
        QVERIFY(s.panel()->resultText().contains(QStringLiteral("--nstates")));
        // the settings as a readable list, not the file's JSON.
        QVERIFY2(s.panel()->resultText().contains(QStringLiteral("Method: DTF-MO\n")) &&
                     s.panel()->resultText().contains(QStringLiteral("Seed: 3\n")) &&
                     s.panel()->resultText().contains(
                         QStringLiteral("Budget: 2 apprenticeship iterations of 60 experiments")) &&
                     !s.panel()->resultText().contains(QStringLiteral("{\"")),
                 qPrintable(s.panel()->resultText()));
        QCOMPARE(s.panel()->convergence()->iterationCount(), 3);
        // The same run reopened from its folder by a new list (as after a restart) reads the same.
        ui::RunList list;
        list.setRoot(s.panel()->runsRoot());
        QCOMPARE(list.state(folder), QStringLiteral("finished"));
    }

    void cancelStopsPromptlyAndTheRunResumes() {
        Studio s;
        s.panel()->setSettings(smoke(2, 800, 3));
        QSignalSpy finished(s.panel(), &ui::RunPanel::runFinished);
        const QString folder = s.panel()->start();
        QVERIFY(!folder.isEmpty());
        QTRY_VERIFY_WITH_TIMEOUT(s.panel()->progressText().contains(QStringLiteral("race step")), 60000);
        QTest::qWait(300);
        QElapsedTimer clock;
        clock.start();
        s.panel()->cancel();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 10000);
        const qint64 ms = clock.elapsed();
        qInfo("stopped %lld ms after cancel", static_cast<long long>(ms));
        QVERIFY2(ms <= 10000, qPrintable(QString::number(ms))); // generous: see the stall bound above
        QVERIFY(!finished[0][1].toBool());
        QCOMPARE(s.panel()->runList()->state(folder), QStringLiteral("stopped"));
        QVERIFY(!QFile::exists(folder + QStringLiteral("/result.json")));
        QVERIFY(!QDir(folder + QStringLiteral("/races"))
                     .entryList({QStringLiteral("*.checkpoint")}, QDir::Files)
                     .isEmpty());
        QVERIFY(!core::DemonstrationDesign::open(folder.toStdString()).finished());
        // Resumed from the panel, it finishes.
        QVERIFY(s.panel()->resume(folder));
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 2, 180000);
        QVERIFY(finished[1][1].toBool());
        QCOMPARE(s.panel()->runList()->state(folder), QStringLiteral("finished"));
    }

    void severalRunsQueueAndRunInTurn() {
        Studio s;
        s.panel()->setSettings(smoke(1, 60, 1));
        QSignalSpy finished(s.panel(), &ui::RunPanel::runFinished);
        const QString first = s.panel()->start();
        const QString second = s.panel()->start(); // same settings: a folder of its own
        QVERIFY(!first.isEmpty() && !second.isEmpty() && first != second);
        QCOMPARE(s.panel()->runList()->state(first), QStringLiteral("running"));
        QCOMPARE(s.panel()->runList()->state(second), QStringLiteral("queued"));
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 2, 120000);
        QCOMPARE(finished[0][0].toString(), first);
        QCOMPARE(finished[1][0].toString(), second);
        // The same seed gave the same design.
        QCOMPARE(core::RunFolder(first.toStdString()).result().json(),
                 core::RunFolder(second.toStdString()).result().json());
    }

    /// A run folder begun with these settings on the short DE, with `iterations` lines of its record.
    static core::RunFolder begun(const QTemporaryDir& tmp, const QString& name, core::DesignSettings s,
                                 int iterations = 0) {
        s.missionPath.clear();
        const core::RunFolder f =
            core::RunFolder::create(tmp.filePath(name).toStdString(), s, test::shortDE());
        std::vector<std::string> lines;
        for (int i = 0; i < iterations; ++i) {
            core::LearningIteration it;
            it.iteration = i;
            it.machine.states.emplace_back();
            lines.push_back(core::RunFolder::iterationLine(1, it));
        }
        f.writeIterations(lines);
        return f;
    }

    void unsavedEditsAskFirstAndTheRunRecordsWhatItRan() {
        // A design started with unsaved edits asks: Cancel starts nothing; Run the edited version runs the
        // mission in the editor and names no file; Save saves first and the run names the file, which then
        // holds what it ran.
        Studio s;
        QMessageBox::StandardButton answer = QMessageBox::Cancel;
        QStringList asked;
        s.window->setPrompts(
            [&](const QString& title, const QString&, QMessageBox::StandardButtons buttons) {
                asked << title;
                [&] {
                    QVERIFY(buttons.testFlag(QMessageBox::Ignore) && buttons.testFlag(QMessageBox::Save));
                }();
                return answer;
            },
            [](const QString&, const QString&) {});
        DesignSettings manual = smoke(1, 60, 1);
        manual.method = DesignMethod::Manual;
        s.panel()->setSettings(manual);
        ui::MissionDocument* doc = s.window->document();
        std::vector<sim::Vec2> moved = doc->robots(0, 0);
        moved[0].x += 0.01;
        doc->undoStack()->push(new ui::MoveRobots(doc, 0, 0, moved, QStringLiteral("nudge")));
        QVERIFY(doc->isModified());
        const std::string onDisk =
            core::missionIdentity(core::MissionFile::load(doc->filePath().toStdString()));
        const std::string inEditor = core::missionIdentity(doc->mission());
        QVERIFY(onDisk != inEditor);

        QCOMPARE(s.panel()->start(), QString());
        QCOMPARE(asked.size(), 1);
        QVERIFY2(s.panel()->message().contains(QStringLiteral("unsaved edits")),
                 qPrintable(s.panel()->message()));

        QSignalSpy finished(s.panel(), &ui::RunPanel::runFinished);
        answer = QMessageBox::Ignore;
        const QString edited = s.panel()->start();
        QVERIFY2(!edited.isEmpty(), qPrintable(s.panel()->message()));
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
        const core::RunFolder ranEdited(edited.toStdString());
        QCOMPARE(core::missionIdentity(ranEdited.mission()), inEditor);
        QVERIFY(ranEdited.settings().missionPath.empty());
        QVERIFY(doc->isModified()); // still unsaved
        s.panel()->openRun(edited);
        QVERIFY2(s.panel()->resultText().contains(QStringLiteral("from unsaved edits, not a file")),
                 qPrintable(s.panel()->resultText()));

        answer = QMessageBox::Save;
        const QString saved = s.panel()->start();
        QVERIFY2(!saved.isEmpty(), qPrintable(s.panel()->message()));
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 2, 60000);
        QVERIFY(!doc->isModified());
        const core::RunFolder ranSaved(saved.toStdString());
        QCOMPARE(ranSaved.settings().missionPath, doc->filePath().toStdString());
        QCOMPARE(core::missionIdentity(core::MissionFile::load(doc->filePath().toStdString())), inEditor);
        QCOMPARE(core::missionIdentity(ranSaved.mission()), inEditor);
        // Without edits nothing is asked.
        QVERIFY(!s.panel()->start().isEmpty());
        QCOMPARE(asked.size(), 3);
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 3, 60000);
    }

    void committedDesignsOpenInReplayAndController() {
        // The twelve-mission experiment's designs, as committed: the run list shows their mission, and one
        // of each method opens in Replay (its run simulated again) and in Controller, from its folder alone.
        Studio s;
        QStringList told;
        s.window->setPrompts(
            [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Yes; },
            [&](const QString& title, const QString& text) { told << title + ": " + text; });
        const QString committed = QStringLiteral(DTF_MISSIONS_DIR "/../bench/results/twelve-missions/runs");
        s.panel()->setRunsRoot(committed);
        QVERIFY(s.panel()->runList()->folders().size() >=
                288); // six designs of 4 methods on 12 missions, and more
        for (const char* method : {"mo", "2so", "2so-seq", "manual"}) {
            const QString folder =
                QDir(committed).absoluteFilePath(QStringLiteral("EA/%1/design-1").arg(QLatin1String(method)));
            QCOMPARE(s.panel()->runList()->state(folder), QStringLiteral("finished"));
            const QList<QTreeWidgetItem*> rows = s.panel()->runList()->findItems(
                QStringLiteral("EA/%1/design-1").arg(QLatin1String(method)), Qt::MatchExactly, 0);
            QCOMPARE(rows.size(), 1);
            QCOMPARE(rows[0]->text(1), QStringLiteral("EA")); // the bundled EA: no "(edited)"
            QVERIFY2(s.window->openRunResult(folder, 1), qPrintable(told.join('\n')));
            QCOMPARE(s.window->replayView()->frameCount(), 1201); // 120 s of 100-ms steps, and the start
            const core::DesignResult r = core::RunFolder(folder.toStdString()).result();
            const QString text = s.window->controllerView()->automodeText();
            QVERIFY2(text.contains(QString::fromStdString(core::formatFsmString(r.controller.first))),
                     qPrintable(text));
        }
        QVERIFY2(told.isEmpty(), qPrintable(told.join('\n')));
    }

    void figuresGroupByMissionNotName() {
        // In the Figures tab as on the command line: a design of the bundled AB and one of an edited AB are
        // two missions, and a copied run folder is one design, with a warning naming both folders.
        Studio s;
        const core::Mission bundled = core::MissionFile::load(DTF_MISSIONS_DIR "/AB.json");
        core::Mission edited = bundled;
        edited.subMissions[1].demonstrations[2].robots[3].y += 0.01;
        const QString runs = s.dir.filePath(QStringLiteral("grouped"));
        DesignSettings manual = smoke(1, 60, 1);
        manual.method = DesignMethod::Manual;
        manual.budget.scoreRuns = 2;
        for (const auto& [m, name] : {std::pair{bundled, "bundled"}, std::pair{edited, "edited"}}) {
            core::DemonstrationDesign d = core::DemonstrationDesign::create(
                (runs + '/' + QLatin1String(name)).toStdString(), manual, m);
            QVERIFY(d.run().has_value());
        }
        std::filesystem::copy((runs + QStringLiteral("/bundled")).toStdString(),
                              (runs + QStringLiteral("/copy")).toStdString(),
                              std::filesystem::copy_options::recursive);
        ui::FigureBrowser* f = s.window->figureBrowser();
        QVERIFY2(f->openExperiment(runs), qPrintable(f->message()));
        QCOMPARE(f->warnings().size(), 1);
        QVERIFY2(f->warnings()[0].contains(QStringLiteral("bundled")) &&
                     f->warnings()[0].contains(QStringLiteral("copy")),
                 qPrintable(f->warnings()[0]));
        QVERIFY2(f->message().contains(QStringLiteral("2 designs")) &&
                     f->message().contains(QStringLiteral("2 missions")) &&
                     f->message().contains(QStringLiteral("Warning: the same design twice")),
                 qPrintable(f->message()));
        QStringList names;
        for (int i = 0; i < f->figureCount(); ++i) {
            names << f->figureName(i);
        }
        QVERIFY2(names.contains(QStringLiteral("weights-AB")) &&
                     names.contains(QStringLiteral("weights-AB-edited-1")),
                 qPrintable(names.join(' ')));
    }

    void summaryOfAnUnfinishedRunCountsInEnglish() {
        // "1 iteration", not "1 iterations"; the manual baseline shows its machines.
        QTemporaryDir tmp;
        core::DesignSettings settings;
        QVERIFY(ui::runSummary(begun(tmp, QStringLiteral("one"), settings, 1))
                    .contains(QStringLiteral("Not finished: 1 iteration so far.")));
        QVERIFY(ui::runSummary(begun(tmp, QStringLiteral("two"), settings, 2))
                    .contains(QStringLiteral("Not finished: 2 iterations so far.")));
        // The mission it ran, by name and identity; not a file, when it came from unsaved edits.
        const QString summary = ui::runSummary(begun(tmp, QStringLiteral("three"), settings));
        QVERIFY2(summary.contains(QStringLiteral("Mission: DE (identity %1), from unsaved edits")
                                      .arg(QString::fromStdString(core::missionIdentity(test::shortDE())))),
                 qPrintable(summary));
        settings.method = DesignMethod::Manual;
        settings.baselineFolder = "/somewhere/baseline";
        const QString manual = ui::runSummary(begun(tmp, QStringLiteral("manual"), settings));
        QVERIFY2(manual.contains(QStringLiteral("Method: manual\n")) &&
                     manual.contains(QStringLiteral("Baseline machines: /somewhere/baseline")) &&
                     !manual.contains(QStringLiteral("Budget")),
                 qPrintable(manual));
    }

    void warmStartIsASettingOfTheRacingMethods() {
        // The form shows and returns the warm start; the manual baseline races nothing, so the box is off
        // for it. The run summary says it.
        ui::DesignSettingsForm form;
        auto* box = form.findChild<QCheckBox*>();
        QVERIFY(box != nullptr);
        // The recommended method first and chosen, started as recommended; the paper's one click away.
        const core::RecommendedMethod recommended = core::recommendedMethod();
        QCOMPARE(form.settings().method, recommended.method);
        QCOMPARE(form.settings().warmStart, recommended.warmStart);
        auto* list = form.findChild<QComboBox*>();
        QVERIFY(list != nullptr && list->itemText(0).endsWith(QStringLiteral("(recommended)")));
        QCOMPARE(list->findData(static_cast<int>(DesignMethod::Mo)), 1);
        list->setCurrentIndex(list->findData(static_cast<int>(DesignMethod::TwoSo)));
        QVERIFY(!form.settings().warmStart); // the paper's methods race as the paper's irace did
        DesignSettings s;
        s.method = DesignMethod::TwoSoSeq;
        s.warmStart = true;
        form.setSettings(s);
        QVERIFY(box->isEnabled() && box->isChecked());
        QVERIFY(form.settings().warmStart);
        s.method = DesignMethod::Manual;
        form.setSettings(s);
        QVERIFY(!box->isEnabled());
        QVERIFY(!form.settings().warmStart);
        s.method = DesignMethod::Mo;
        s.warmStart = false;
        form.setSettings(s);
        QVERIFY(box->isEnabled() && !form.settings().warmStart);
        s.warmStart = true;
        QTemporaryDir tmp;
        QVERIFY(
            ui::runSummary(begun(tmp, QStringLiteral("warm"), s)).contains(QStringLiteral("warm-started")));
        s.warmStart = false;
        QVERIFY(!ui::runSummary(begun(tmp, QStringLiteral("cold"), s)).contains(QStringLiteral("warm")));
    }

    void settingsThatDoNotFitAreRefused() {
        Studio s;
        QApplication::processEvents();
        const QRect list = s.panel()->runList()->geometry();
        s.panel()->setSettings(smoke(2, 10, 0)); // below one race
        QCOMPARE(s.panel()->start(), QString());
        QVERIFY2(s.panel()->message().contains(QStringLiteral("budget")), qPrintable(s.panel()->message()));
        QVERIFY(!s.panel()->isBusy());
        // the message has a fixed room; the panel does not jump.
        QApplication::processEvents();
        QCOMPARE(s.panel()->runList()->geometry(), list);
    }

    void manualRunOfAMissionSavedElsewhereAndAFailedRun() {
        // The studio's mission is saved in a temporary folder, with no baseline/ beside it: the manual
        // baseline takes the bundled machines of its labels.
        Studio s;
        DesignSettings manual = smoke(1, 60, 1);
        manual.method = DesignMethod::Manual;
        s.panel()->setSettings(manual);
        QSignalSpy finished(s.panel(), &ui::RunPanel::runFinished);
        const QString folder = s.panel()->start();
        QVERIFY2(!folder.isEmpty(), qPrintable(s.panel()->message()));
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
        QVERIFY2(finished[0][1].toBool(), qPrintable(s.panel()->progressText()));
        QCOMPARE(s.panel()->runList()->state(folder), QStringLiteral("finished"));
        // A run that failed is listed as failed, with its reason, and cannot be resumed.
        const std::string failed = s.dir.filePath(QStringLiteral("runs/failed")).toStdString();
        manual.missionPath = s.window->document()->filePath().toStdString();
        manual.baselineFolder = s.dir.filePath(QStringLiteral("nowhere")).toStdString();
        core::DemonstrationDesign d = core::DemonstrationDesign::create(failed, manual, shortDE());
        QVERIFY_THROWS_EXCEPTION(core::ControllerFileError, d.run());
        s.panel()->runList()->refresh();
        const QString f = QString::fromStdString(failed);
        QCOMPARE(s.panel()->runList()->state(f), QStringLiteral("failed"));
        const QList<QTreeWidgetItem*> items =
            s.panel()->runList()->findItems(QStringLiteral("failed"), Qt::MatchExactly, 0);
        QCOMPARE(items.size(), 1);
        QVERIFY2(items[0]->text(4).startsWith(QStringLiteral("failed: ")) &&
                     items[0]->text(4).contains(QStringLiteral("nowhere/D.json")),
                 qPrintable(items[0]->text(4)));
        QVERIFY(!s.panel()->resume(f));
        QVERIFY(s.panel()->message().contains(QStringLiteral("stopped run")));
        // A run another process works on (its folder locked) is listed as in use, not resumable.
        {
            const base::FolderLock other(failed);
            s.panel()->runList()->refresh();
            QCOMPARE(s.panel()->runList()->state(f), QStringLiteral("busy"));
            QVERIFY(!s.panel()->resume(f));
        }
        s.panel()->runList()->refresh();
        QCOMPARE(s.panel()->runList()->state(f), QStringLiteral("failed"));
    }

    void figuresOfTheStudiosOwnRunsAndEditedMissionsMarked() {
        // the Figures tab reads the runs folder the Runs tab uses; Export is disabled
        // while nothing is shown; runs of an edited mission are told from those of the bundled one.
        Studio s;
        ui::FigureBrowser* f = s.window->figureBrowser();
        auto* exportOne = f->findChild<QPushButton*>(QStringLiteral("exportFigure"));
        auto* exportAll = f->findChild<QPushButton*>(QStringLiteral("exportAllFigures"));
        QVERIFY(exportOne != nullptr && exportAll != nullptr);
        QVERIFY(!exportOne->isEnabled() && !exportAll->isEnabled());
        DesignSettings manual = smoke(1, 60, 1);
        manual.method = DesignMethod::Manual;
        s.panel()->setSettings(manual);
        QSignalSpy finished(s.panel(), &ui::RunPanel::runFinished);
        const QString edited = s.panel()->start(); // the studio's mission: shortDE, not the bundled DE
        QVERIFY(!edited.isEmpty());
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
        // A run of the bundled DE beside it, as `dtf design` would write it.
        const QString bundled = s.dir.filePath(QStringLiteral("runs/bundled-DE"));
        manual.missionPath = std::string(DTF_MISSIONS_DIR) + "/DE.json";
        manual.baselineFolder.clear();
        core::DemonstrationDesign d = core::DemonstrationDesign::create(
            bundled.toStdString(), manual, core::MissionFile::load(manual.missionPath));
        QVERIFY(d.run().has_value());
        s.panel()->runList()->refresh();
        const auto missionShown = [&](const QString& folder) {
            for (int i = 0; i < s.panel()->runList()->topLevelItemCount(); ++i) {
                QTreeWidgetItem* item = s.panel()->runList()->topLevelItem(i);
                if (item->data(0, Qt::UserRole + 1).toString() == folder) {
                    return item->text(1);
                }
            }
            return QStringLiteral("<not listed>");
        };
        QCOMPARE(missionShown(edited), QStringLiteral("DE (edited)"));
        QCOMPARE(missionShown(bundled), QStringLiteral("DE"));
        // The figures of those runs: both designs, and exports enabled.
        QVERIFY2(f->openExperiment(s.panel()->runsRoot()), qPrintable(f->message()));
        QVERIFY(f->figureCount() > 0);
        QVERIFY2(f->message().contains(QStringLiteral("2 designs")), qPrintable(f->message()));
        QVERIFY(exportOne->isEnabled() && exportAll->isEnabled());
        // A folder with neither results nor runs says so.
        QVERIFY(!f->openExperiment(s.dir.filePath(QStringLiteral("runs/bundled-DE/races"))));
        QVERIFY2(f->message().contains(QStringLiteral("holds no finished design")), qPrintable(f->message()));
    }

    void figuresOfAnExperimentShowInTheWindow() {
        // A real experiment (DTF-MO and the manual baseline, two designs each, on the short DE) opened in
        // the Figures tab: its four figures, the box plot with a box per method, and what it says.
        Studio s;
        ui::FigureBrowser* f = s.window->figureBrowser();
        QVERIFY(!f->openExperiment(s.dir.filePath(QStringLiteral("nothing"))));
        QVERIFY2(f->message().contains(QStringLiteral("nothing: no such folder or file")),
                 qPrintable(f->message()));
        const QString missions = s.dir.filePath(QStringLiteral("missions"));
        QDir().mkpath(missions + QStringLiteral("/baseline"));
        core::MissionFile::save(shortDE(), (missions + QStringLiteral("/DE.json")).toStdString());
        core::ProtocolPreset p;
        p.name = "test";
        p.missions = {"DE"};
        p.designs = 2;
        p.budget = {1, 60, 1, 2, 2};
        p.methods = {DesignMethod::Mo, DesignMethod::Manual};
        const QString out = s.dir.filePath(QStringLiteral("experiment"));
        core::ExperimentProtocol protocol(p, missions.toStdString(), out.toStdString());
        QVERIFY(protocol.run());
        QVERIFY(QFile::exists(out + QStringLiteral("/results.json")));
        QVERIFY2(f->openExperiment(out), qPrintable(f->message()));
        QStringList names;
        for (int i = 0; i < f->figureCount(); ++i) {
            names << f->figureName(i);
        }
        QCOMPARE(names, (QStringList{QStringLiteral("l2-boxplot"), QStringLiteral("weights-DE"),
                                     QStringLiteral("scatter-DE"), QStringLiteral("convergence-DE")}));
        QVERIFY2(f->message().endsWith(QStringLiteral(": 4 designs of 1 mission")), qPrintable(f->message()));
        auto* box = dynamic_cast<ui::L2BoxPlot*>(f->figure(0));
        QVERIFY(box != nullptr);
        QVERIFY(box->boxes(DesignMethod::Mo) != nullptr && box->boxes(DesignMethod::Manual) != nullptr);
        QCOMPARE(box->boxes(DesignMethod::Mo)->data()->size(), 1); // one mission
        QVERIFY(box->boxes(DesignMethod::TwoSo) == nullptr);
    }

    void oneCurrentRunDrivesSummaryPlotReplayAndController() {
        // A single click, or the keyboard, makes a run current; the summary, the convergence plot, Replay
        // and Controller all take that one.
        Studio s;
        const QStringList runs =
            copyCommitted(s.dir.filePath(QStringLiteral("runs")),
                          {QStringLiteral("EA/mo/design-1"), QStringLiteral("EA/mo/design-2"),
                           QStringLiteral("EA/2so/design-1")});
        s.panel()->setRunsRoot(s.dir.filePath(QStringLiteral("runs")));
        ui::RunList* list = s.panel()->runList();
        QCOMPARE(list->folders().size(), 3);
        QSignalSpy replay(s.panel(), &ui::RunPanel::replayRequested);
        QSignalSpy controller(s.panel(), &ui::RunPanel::controllerRequested);
        const QString summaryOf2 = ui::runSummary(core::RunFolder(runs[2].toStdString()));
        QVERIFY(clickRow(list, runs[2]));
        QCOMPARE(list->selectedFolder(), runs[2]);
        QCOMPARE(s.panel()->resultText(), summaryOf2);
        QCOMPARE(s.panel()->convergence()->title(), QStringLiteral("EA/2so/design-1"));
        QCOMPARE(s.panel()->convergence()->iterationCount(),
                 static_cast<int>(core::RunFolder(runs[2].toStdString()).iterations().size()));
        QTest::mouseClick(button(s.panel(), QStringLiteral("Controller")), Qt::LeftButton);
        QCOMPARE(controller.size(), 1);
        QCOMPARE(controller[0][0].toString(), runs[2]);
        s.window->showTab(1);
        // Down with the keyboard: the next row (sorted by folder: EA/mo/design-1) is current everywhere.
        QTest::keyClick(list, Qt::Key_Down);
        QCOMPARE(list->selectedFolder(), runs[0]);
        QCOMPARE(s.panel()->resultText(), ui::runSummary(core::RunFolder(runs[0].toStdString())));
        QCOMPARE(s.panel()->convergence()->title(), QStringLiteral("EA/mo/design-1"));
        QTest::mouseClick(button(s.panel(), QStringLiteral("Replay")), Qt::LeftButton);
        QCOMPARE(replay.size(), 1);
        QCOMPARE(replay[0][0].toString(), runs[0]);
    }

    void filterSortAndRefreshTheCommittedRuns() {
        // 288 runs and more: narrowed by mission, method and text, sorted by L2 and date as numbers, and a
        // refresh with nothing changed reads no run again.
        Studio s;
        ui::RunPanel* p = s.panel();
        auto* mission = p->findChild<QComboBox*>(QStringLiteral("missionFilter"));
        auto* method = p->findChild<QComboBox*>(QStringLiteral("methodFilter"));
        auto* state = p->findChild<QComboBox*>(QStringLiteral("stateFilter"));
        auto* text = p->findChild<QLineEdit*>(QStringLiteral("textFilter"));
        QVERIFY(mission != nullptr && method != nullptr && state != nullptr && text != nullptr);
        p->setRunsRoot(kCommitted);
        ui::RunList* list = p->runList();
        QVERIFY(list->folders().size() >= 288);
        QElapsedTimer clock;
        clock.start();
        p->runList()->refresh();
        const qint64 ms = clock.elapsed();
        qInfo("refresh of %lld runs, none changed: %lld ms, %d read",
              static_cast<long long>(list->folders().size()), static_cast<long long>(ms),
              list->lastRefreshReads());
        QCOMPARE(list->lastRefreshReads(), 0);
        QVERIFY2(ms < 2000, qPrintable(QString::number(ms))); // generous: a shared machine

        // The mission EA with the keyboard, then DTF-2SO-seq.
        mission->setFocus();
        QTest::keyClicks(mission, QStringLiteral("EA"));
        QCOMPARE(mission->currentData().toString(), QStringLiteral("EA"));
        for (const QString& f : list->visibleFolders()) {
            QVERIFY2(f.contains(QStringLiteral("/EA/")), qPrintable(f));
        }
        const int ea = static_cast<int>(list->visibleFolders().size());
        QVERIFY(ea >= 24);
        method->setCurrentIndex(method->findData(QStringLiteral("DTF-2SO-seq")));
        QVERIFY(method->currentIndex() > 0);
        QVERIFY(!list->visibleFolders().isEmpty());
        for (const QString& f : list->visibleFolders()) {
            QVERIFY2(f.contains(QStringLiteral("/EA/2so-seq/")), qPrintable(f));
        }
        method->setCurrentIndex(0);
        QCOMPARE(static_cast<int>(list->visibleFolders().size()), ea);
        // Any text of a row: "design-3" of EA's four methods.
        QTest::keyClicks(text, QStringLiteral("design-3"));
        QCOMPARE(list->visibleFolders().size(), 4);
        text->clear();
        state->setCurrentIndex(state->findData(QStringLiteral("failed")));
        QVERIFY(list->visibleFolders().isEmpty());
        state->setCurrentIndex(0);

        // Sorted by L2, a click on its header: ascending as numbers; again: descending.
        clickHeader(list, ui::RunList::L2Column);
        const auto l2s = [&] {
            std::vector<double> v;
            for (int i = 0; i < list->topLevelItemCount(); ++i) {
                if (!list->topLevelItem(i)->isHidden()) {
                    v.push_back(list->topLevelItem(i)->text(ui::RunList::L2Column).toDouble());
                }
            }
            return v;
        };
        std::vector<double> v = l2s();
        QCOMPARE(static_cast<int>(v.size()), ea);
        QVERIFY(std::is_sorted(v.begin(), v.end()));
        clickHeader(list, ui::RunList::L2Column);
        v = l2s();
        QVERIFY(std::is_sorted(v.rbegin(), v.rend()));
        clickHeader(list, ui::RunList::DateColumn);
        QCOMPARE(list->sortColumn(), static_cast<int>(ui::RunList::DateColumn));
    }

    void l2AndSeedSortAsNumbers() {
        // "12.500" after "2.000", not between "1.xxx" and "2.xxx" as text would put it.
        Studio s;
        const QString root = s.dir.filePath(QStringLiteral("runs"));
        const QStringList runs =
            copyCommitted(root, {QStringLiteral("EA/mo/design-1"), QStringLiteral("EA/mo/design-2"),
                                 QStringLiteral("EA/mo/design-3")});
        const std::string result = (runs[0] + QStringLiteral("/result.json")).toStdString();
        nlohmann::json j = nlohmann::json::parse(std::ifstream(result));
        j["score"]["l2"] = 12.5;
        std::ofstream(result) << j.dump();
        s.panel()->setRunsRoot(root);
        ui::RunList* list = s.panel()->runList();
        clickHeader(list, ui::RunList::L2Column);
        QCOMPARE(list->header()->sortIndicatorOrder(), Qt::AscendingOrder);
        QCOMPARE(list->visibleFolders().last(), runs[0]);
        QCOMPARE(list->topLevelItem(2)->text(ui::RunList::L2Column), QStringLiteral("12.500"));
    }

    void deleteTrashesOrAsksAndNeverTakesARunningOne() {
        Studio s;
        const QString root = s.dir.filePath(QStringLiteral("runs"));
        const QStringList runs =
            copyCommitted(root, {QStringLiteral("EA/mo/design-1"), QStringLiteral("EA/mo/design-2"),
                                 QStringLiteral("EA/mo/design-3")});
        s.panel()->setRunsRoot(root);
        ui::RunList* list = s.panel()->runList();
        // A trash: the folder moves there, nothing is asked.
        const QString trash = s.dir.filePath(QStringLiteral("trash"));
        QDir().mkpath(trash);
        QStringList asked;
        bool answer = false;
        s.panel()->setTrash(
            [&](const QString& f) { return QDir().rename(f, trash + '/' + QFileInfo(f).fileName()); });
        s.panel()->setDeletePrompt([&](const QStringList& folders) {
            asked << folders;
            return answer;
        });
        QVERIFY(clickRow(list, runs[0]));
        QTest::keyClick(list, Qt::Key_Delete);
        QVERIFY(!QFileInfo::exists(runs[0]));
        QVERIFY(QFileInfo::exists(trash + QStringLiteral("/design-1")));
        QVERIFY(asked.isEmpty());
        QVERIFY(!list->folders().contains(runs[0]));
        // No trash here: deleted for good only when confirmed.
        s.panel()->setTrash([](const QString&) { return false; });
        QVERIFY(clickRow(list, runs[1]));
        QVERIFY(clickRow(list, runs[2], Qt::ControlModifier));
        QCOMPARE(list->selectedFolders(), (QStringList{runs[1], runs[2]}));
        QTest::mouseClick(s.panel()->deleteButton(), Qt::LeftButton);
        QCOMPARE(asked, (QStringList{runs[1], runs[2]}));
        QVERIFY(QFileInfo::exists(runs[1]) && QFileInfo::exists(runs[2]));
        QVERIFY2(s.panel()->message().contains(QStringLiteral("not confirmed")),
                 qPrintable(s.panel()->message()));
        answer = true;
        QTest::mouseClick(s.panel()->deleteButton(), Qt::LeftButton);
        QVERIFY(!QFileInfo::exists(runs[1]) && !QFileInfo::exists(runs[2]));
        QVERIFY(list->folders().isEmpty());
        // A running and a queued design are never deleted, whatever the answer.
        s.panel()->setSettings(smoke(2, 800, 3));
        QSignalSpy finished(s.panel(), &ui::RunPanel::runFinished);
        const QString running = s.panel()->start(), queued = s.panel()->start();
        QVERIFY(!running.isEmpty() && !queued.isEmpty());
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(running + QStringLiteral("/settings.json")), 60000);
        s.panel()->runList()->refresh(QStringList{running}, QStringList{queued});
        asked.clear();
        QCOMPARE(s.panel()->deleteRuns({running, queued}), 0);
        QVERIFY(asked.isEmpty());
        QVERIFY(QFileInfo::exists(running + QStringLiteral("/settings.json")));
        QVERIFY2(s.panel()->message().contains(QStringLiteral("Not deleted while running, queued")),
                 qPrintable(s.panel()->message()));
        s.panel()->stopAll();
        QTRY_VERIFY_WITH_TIMEOUT(!s.panel()->isBusy(), 30000);
    }

    void compareIsForExactlyTwoRuns() {
        Studio s;
        const QString root = s.dir.filePath(QStringLiteral("runs"));
        const QStringList runs =
            copyCommitted(root, {QStringLiteral("EA/mo/design-1"), QStringLiteral("EA/2so/design-1"),
                                 QStringLiteral("EA/2so-seq/design-1")});
        s.panel()->setRunsRoot(root);
        ui::RunList* list = s.panel()->runList();
        QPushButton* compare = s.panel()->compareButton();
        QVERIFY(compare != nullptr && compare->text() == QStringLiteral("Compare"));
        QSignalSpy asked(s.panel(), &ui::RunPanel::compareRequested);
        QVERIFY(clickRow(list, runs[1]));
        QVERIFY(!compare->isEnabled());
        QVERIFY(clickRow(list, runs[0], Qt::ControlModifier));
        QVERIFY(compare->isEnabled());
        QTest::mouseClick(compare, Qt::LeftButton);
        QCOMPARE(asked.size(), 1);
        // In the list's order (by folder: 2so before 2so-seq before mo).
        QCOMPARE(asked[0][0].toString(), runs[1]);
        QCOMPARE(asked[0][1].toString(), runs[0]);
        QVERIFY(clickRow(list, runs[2], Qt::ControlModifier));
        QVERIFY(!compare->isEnabled());
        QVERIFY(!s.panel()->compareSelected());
        QCOMPARE(asked.size(), 1);
    }

    void theWindowComparesTheTwoRunsSelected() {
        Studio s;
        const QString root = s.dir.filePath(QStringLiteral("runs"));
        const QStringList runs =
            copyCommitted(root, {QStringLiteral("EA/mo/design-1"), QStringLiteral("EA/2so/design-1")});
        s.panel()->setRunsRoot(root);
        QVERIFY(clickRow(s.panel()->runList(), runs[0]));
        QVERIFY(clickRow(s.panel()->runList(), runs[1], Qt::ControlModifier));
        QTest::mouseClick(s.panel()->compareButton(), Qt::LeftButton);
        // The Compare tab, with both runs and their scores.
        auto* tabs = s.window->findChild<QTabWidget*>();
        QCOMPARE(tabs->currentWidget(), s.window->compareView());
        const QString a = s.window->compareView()->runLabel(0), b = s.window->compareView()->runLabel(1);
        QVERIFY2(a.contains(QStringLiteral("L2")) && b.contains(QStringLiteral("L2")),
                 qPrintable(a + " | " + b));
        QVERIFY(a.contains(QStringLiteral("DTF-2SO")) != b.contains(QStringLiteral("DTF-2SO")));
    }

    void theWindowAsksBeforeALongDesignAndBeforeDeletingForGood() {
        Studio s;
        QStringList asked;
        QMessageBox::StandardButton answer = QMessageBox::No;
        s.window->setPrompts(
            [&](const QString& title, const QString&, QMessageBox::StandardButtons) {
                asked << title;
                return answer;
            },
            [](const QString&, const QString&) {});
        const QString root = s.dir.filePath(QStringLiteral("runs"));
        const QStringList runs =
            copyCommitted(root, {QStringLiteral("EA/mo/design-1"), QStringLiteral("EA/mo/design-2")});
        s.panel()->setRunsRoot(root);
        DesignSettings paper;
        paper.method = DesignMethod::Mo;
        paper.budget = core::DesignBudget::paper();
        s.panel()->setSettings(paper);
        // Hours at this machine's pace: the window asks, and No starts nothing.
        QTest::mouseClick(button(s.panel(), QStringLiteral("Start design")), Qt::LeftButton);
        QCOMPARE(asked, QStringList{QStringLiteral("A long design")});
        QVERIFY(!s.panel()->isBusy());
        QCOMPARE(s.panel()->runList()->folders().size(), 2);
        // Without a trash, the window asks before deleting for good; No keeps the run.
        s.panel()->setTrash([](const QString&) { return false; });
        QVERIFY(clickRow(s.panel()->runList(), runs[0]));
        QTest::mouseClick(s.panel()->deleteButton(), Qt::LeftButton);
        QCOMPARE(asked.size(), 2);
        QCOMPARE(asked[1], QStringLiteral("Delete for good?"));
        QVERIFY(QFileInfo::exists(runs[0]));
        answer = QMessageBox::Yes;
        QTest::mouseClick(s.panel()->deleteButton(), Qt::LeftButton);
        QVERIFY(!QFileInfo::exists(runs[0]));
    }

    void theWindowOffersTheInterruptedDesignsAtStart() {
        QTemporaryDir runs; // outlives the windows
        QString folder;
        {
            Studio s;
            s.panel()->setRunsRoot(runs.path());
            s.panel()->setSettings(smoke(2, 300, 2));
            folder = s.panel()->start();
            QVERIFY(!folder.isEmpty());
            QTRY_VERIFY_WITH_TIMEOUT(s.panel()->progressText().contains(QStringLiteral("race step")), 60000);
            QVERIFY(s.window->close()); // answered yes: stop it
        }
        Studio again;
        again.panel()->setRunsRoot(runs.path());
        QStringList told;
        QMessageBox::StandardButton answer = QMessageBox::Cancel;
        again.window->setPrompts(
            [&](const QString& title, const QString& text, QMessageBox::StandardButtons) {
                told << title + ": " + text;
                return answer;
            },
            [](const QString&, const QString&) {});
        // Cancel: asked again at the next start.
        QCOMPARE(again.window->offerInterruptedRuns(), 0);
        QCOMPARE(told.size(), 1);
        QVERIFY2(told[0].contains(folder), qPrintable(told[0]));
        QCOMPARE(again.panel()->interruptedRuns(), QStringList{folder});
        // Yes: resumed, on the Runs tab.
        again.window->showTab(0);
        answer = QMessageBox::Yes;
        QSignalSpy finished(again.panel(), &ui::RunPanel::runFinished);
        QCOMPARE(again.window->offerInterruptedRuns(), 1);
        QCOMPARE(again.window->findChild<QTabWidget*>()->currentWidget(), again.panel());
        QVERIFY(again.panel()->interruptedRuns().isEmpty());
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 120000);
        QVERIFY(finished[0][1].toBool());
        // Nothing left to offer.
        QCOMPARE(again.window->offerInterruptedRuns(), 0);
        QCOMPARE(told.size(), 2);
    }

    void theLastSettingsComeBackAfterARestart() {
        {
            Studio s;
            QCOMPARE(s.panel()->settings().budget, core::DesignBudget::paper()); // the first start
            QTest::mouseClick(button(s.panel()->settingsForm(), QStringLiteral("smoke")), Qt::LeftButton);
            QComboBox* method = s.panel()->settingsForm()->methodBox();
            method->setCurrentIndex(method->findData(static_cast<int>(DesignMethod::TwoSoSeq)));
            QCOMPARE(s.panel()->settings().budget, core::DesignBudget::smoke());
            QVERIFY(s.window->close());
        }
        Studio again;
        QCOMPARE(again.panel()->settings().budget, core::DesignBudget::smoke());
        QCOMPARE(again.panel()->settings().method, DesignMethod::TwoSoSeq);
    }

    void theExpectedDurationIsShownAndLongDesignsAsk() {
        Studio s;
        auto* expected = s.panel()->findChild<QLabel*>(QStringLiteral("expectedDuration"));
        QVERIFY(expected != nullptr);
        QCOMPARE(expected->text(), QStringLiteral("no estimate yet"));
        // Three DTF-MO designs of this machine's experiment: their seconds per experiment, scaled.
        const QString root = s.dir.filePath(QStringLiteral("runs"));
        const QStringList runs =
            copyCommitted(root, {QStringLiteral("EA/mo/design-1"), QStringLiteral("EA/mo/design-2"),
                                 QStringLiteral("EA/mo/design-3")});
        QTest::mouseClick(button(s.panel(), QStringLiteral("Refresh")), Qt::LeftButton);
        DesignSettings paper;
        paper.method = DesignMethod::Mo;
        paper.budget = core::DesignBudget::paper();
        s.panel()->setSettings(paper);
        s.panel()->setThreads(2);
        QVERIFY2(expected->text().startsWith(QStringLiteral("expected ≈ ")) &&
                     expected->text().contains(QStringLiteral("3 recent DTF-MO designs here")),
                 qPrintable(expected->text()));
        // The paper's budget at their pace: hours. Asked first; no starts nothing.
        std::vector<double> perExperiment;
        for (const QString& r : runs) {
            const core::RunFolder f(r.toStdString());
            const auto t = f.timing();
            QVERIFY(t.has_value());
            perExperiment.push_back(t->seconds /
                                    static_cast<double>(f.settings().budget.experimentsPerLoop()));
        }
        QVERIFY(*std::min_element(perExperiment.begin(), perExperiment.end()) * 1.5e6 > 3600.0 * 1.0);
        QStringList asked;
        bool answer = false;
        s.panel()->setLongRunPrompt([&](const QString& text) {
            asked << text;
            return answer;
        });
        QTest::mouseClick(button(s.panel(), QStringLiteral("Start design")), Qt::LeftButton);
        QCOMPARE(asked.size(), 1);
        QVERIFY2(asked[0].contains(QStringLiteral("expected ≈")), qPrintable(asked[0]));
        QVERIFY(!s.panel()->isBusy());
        // A smoke design is short: not asked.
        s.panel()->setSettings(smoke(1, 60, 1));
        QVERIFY(!s.panel()->start().isEmpty());
        QCOMPARE(asked.size(), 1);
        s.panel()->stopAll();
        QTRY_VERIFY_WITH_TIMEOUT(!s.panel()->isBusy(), 60000);
    }

    void interruptedRunsAreOfferedAfterARestart() {
        QStringList folders;
        QTemporaryDir runs; // outlives the windows
        {
            Studio s;
            s.panel()->setRunsRoot(runs.path());
            s.panel()->setSettings(smoke(2, 300, 2));
            folders << s.panel()->start() << s.panel()->start();
            QVERIFY(!folders[0].isEmpty() && !folders[1].isEmpty());
            QTRY_VERIFY_WITH_TIMEOUT(s.panel()->progressText().contains(QStringLiteral("race step")), 60000);
            QVERIFY(s.window->close()); // answered yes: stop them
        }                               // the window waits for the running design to stop
        Studio again;
        again.panel()->setRunsRoot(runs.path());
        QCOMPARE(again.panel()->interruptedRuns(), folders);
        QSignalSpy finished(again.panel(), &ui::RunPanel::runFinished);
        QCOMPARE(again.panel()->resumeInterrupted(), 2);
        QVERIFY(again.panel()->interruptedRuns().isEmpty());
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 2, 240000);
        QVERIFY(finished[0][1].toBool() && finished[1][1].toBool());
        // The same seed gave the same design, one resumed mid-race and one never begun before.
        QCOMPARE(core::RunFolder(folders[0].toStdString()).result().json(),
                 core::RunFolder(folders[1].toStdString()).result().json());
    }

    void timeLeftAfterAResumeFollowsThisSitting() {
        // A run stopped part-way and resumed: the time left comes from this sitting's pace alone (a clock
        // of the test's), not from the whole run's.
        Studio s;
        s.panel()->setSettings(smoke(2, 800, 3));
        QSignalSpy finished(s.panel(), &ui::RunPanel::runFinished);
        const QString folder = s.panel()->start();
        QVERIFY(!folder.isEmpty());
        QTRY_VERIFY_WITH_TIMEOUT(experimentsIn(s.panel()->progressText()).first > 300, 120000);
        s.panel()->cancel();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 30000);
        const long long before = core::RunFolder(folder.toStdString()).timing()->experimentsRun;
        QVERIFY(before > 0);
        double now = 1000.0;
        s.panel()->setClock([&now] { return now; });
        QVERIFY(s.panel()->resume(folder));
        // Past what the folder held (replayed, at no time of this clock), the pace is measured from there.
        long long seen = 0;
        QTRY_VERIFY_WITH_TIMEOUT((seen = experimentsIn(s.panel()->progressText()).first) > before, 120000);
        QVERIFY(!s.panel()->secondsLeft().has_value()); // no time has passed on this clock
        now += 100.0;
        long long used = 0, budget = 0;
        QTRY_VERIFY_WITH_TIMEOUT(
            (std::tie(used, budget) = experimentsIn(s.panel()->progressText()), used > seen) ||
                finished.count() == 2,
            120000);
        QVERIFY(finished.count() == 1);
        QVERIFY(s.panel()->secondsLeft().has_value());
        // The pace began at most at `seen` experiments, at least at `before`: within those bounds.
        const double left = *s.panel()->secondsLeft();
        const double low = 100.0 * static_cast<double>(budget - used) / static_cast<double>(used - before);
        const double high = 100.0 * static_cast<double>(budget - used) / static_cast<double>(used - seen);
        QVERIFY2(left >= low - 1e-6 && left <= high + 1e-6,
                 qPrintable(QStringLiteral("%1 s left, expected %2 to %3 (%4 of %5, before %6, seen %7)")
                                .arg(left)
                                .arg(low)
                                .arg(high)
                                .arg(used)
                                .arg(budget)
                                .arg(before)
                                .arg(seen)));
        QVERIFY2(s.panel()->progressText().contains(QString::fromStdString(base::formatDuration(left)) +
                                                    QStringLiteral(" left")),
                 qPrintable(s.panel()->progressText()));
        s.panel()->cancel();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 2, 30000);
    }

    void evaluateScoresARunOnMoreSeedsAsDtfEvaluate() {
        // "Evaluate…" of a finished run: in the background, the numbers of core::evaluate (what dtf
        // evaluate calls) on the same seeds, per seed and pooled, and the strip plot of them.
        Studio s;
        const QString root = s.dir.filePath(QStringLiteral("runs"));
        const QStringList runs = copyCommitted(root, {QStringLiteral("EA/mo/design-1")});
        s.panel()->setRunsRoot(root);
        QVERIFY(clickRow(s.panel()->runList(), runs[0]));
        ui::EvaluationPanel* e = s.panel()->evaluation();
        e->setSeedCount(4);
        QSignalSpy done(e, &ui::EvaluationPanel::evaluationFinished);
        LatencyProbe probe;
        QTest::mouseClick(s.panel()->evaluateButton(), Qt::LeftButton);
        QVERIFY(e->isBusy());
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 120000);
        QVERIFY(done[0][1].toBool());
        QVERIFY2(probe.worstMs() < 1000.0, qPrintable(QString::number(probe.worstMs())));
        const core::RunFolder run(runs[0].toStdString());
        const core::DesignResult recorded = run.result();
        core::EvaluationSettings settings;
        settings.runs = 4;
        settings.seed = recorded.score.seed;
        settings.threads = 2;
        const core::Evaluation expected = core::evaluate(run.mission(), recorded.controller, settings);
        const ui::SeedScores* got = e->scores();
        QVERIFY(got != nullptr);
        QCOMPARE(got->evaluation.seeds, expected.seeds);
        QCOMPARE(got->measures.size(), expected.subMissions.size() + 1);
        for (std::size_t k = 0; k < expected.subMissions.size(); ++k) {
            QVERIFY(got->measures[k].pooled == expected.subMissions[k].distance); // bit for bit
            for (std::size_t r = 0; r < expected.runs.size(); ++r) {
                QVERIFY(got->measures[k].seeds[r] ==
                        core::featureDistance(expected.runs[r][k], expected.subMissions[k].target));
            }
        }
        QVERIFY(got->measures.back().pooled == expected.l2);
        // The first seeds are those of the design's score: on as many seeds, its recorded L2.
        QCOMPARE(std::vector<std::uint64_t>(expected.seeds.begin(), expected.seeds.begin() + 4),
                 std::vector<std::uint64_t>(recorded.score.seeds.begin(), recorded.score.seeds.begin() + 4));
        QVERIFY2(e->resultText().contains(QStringLiteral("L2 = %1").arg(expected.l2, 0, 'f', 4)),
                 qPrintable(e->resultText()));
        for (int m = 0; m < 3; ++m) {
            QCOMPARE(e->plot()->pointCount(m), 4);
        }
        // Cancel: stops within a few simulations, nothing shown as a score.
        e->setSeedCount(2000);
        QTest::mouseClick(e->evaluateButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(e->progressBar()->value() > 0, 60000);
        QElapsedTimer clock;
        clock.start();
        QTest::mouseClick(e->cancelButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 2, 30000);
        qInfo("evaluation stopped %lld ms after cancel", static_cast<long long>(clock.elapsed()));
        QVERIFY(!done[1][1].toBool());
        QVERIFY2(e->resultText().contains(QStringLiteral("cancelled")), qPrintable(e->resultText()));
    }
};

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("dtf-studio"));
    QApplication::setApplicationName(QStringLiteral("DTF Studio run tests"));
    QStandardPaths::setTestModeEnabled(true);
    TestRunPanel test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_runpanel.moc"
