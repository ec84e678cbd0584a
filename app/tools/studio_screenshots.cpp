// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
//
// dtf-studio-screenshots FOLDER [EXPERIMENT]: the maintainer's tool behind docs/*.png (not installed). It
// opens the real window on the bundled mission AB, puts it in the states a user would (editing, a smoke
// design mid-run, its replay at 60 s, its state diagram, the figures of the smoke experiment EXPERIMENT), and
// saves what the screen shows (QScreen::grabWindow: the display server's pixels, so run it under Xvfb:
// scripts/screenshots.sh). With --replays EXPERIMENT [WARM]: only the replays of EA and BA in the
// twelve-mission experiment (with WARM, the warm-started designs of our method for DTF-2SO-seq's). With
// --own-mission: the arena editor on missions/examples/WG.json, and the replay of a smoke design made on it
// in the run panel. With --first-start: the design settings of a first start. With
// --run-list RUNS (a copy of the twelve-mission experiment's runs): the run list filtered and sorted, and a
// design evaluated on 100 seeds, at 1280x800 and 1600x1000.
#include "core/control/ControllerFile.h"
#include "core/design/DemonstrationDesign.h"
#include "core/design/DesignMethod.h"
#include "core/design/RunFolder.h"
#include "core/mission/MissionFile.h"
#include "ui/MainWindow.h"
#include "ui/controller/ControllerView.h"
#include "ui/document/MissionDocument.h"
#include "ui/editor/ArenaPanel.h"
#include "ui/editor/ArenaScene.h"
#include "ui/editor/ArenaView.h"
#include "ui/editor/DemonstrationEditor.h"
#include "ui/editor/MoveRobots.h"
#include "ui/editor/WallTimeline.h"
#include "ui/plots/ConvergencePlot.h"
#include "ui/plots/FigureBrowser.h"
#include "ui/replay/ReplayView.h"
#include "ui/runs/EvaluationPanel.h"
#include "ui/runs/RunList.h"
#include "ui/runs/RunPanel.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QPainter>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <cstdio>

namespace {
bool shoot(QWidget& w, const QString& path) {
    QTest::qWait(600); // let the window settle and paint
    const QRect g = w.frameGeometry();
    const QPixmap shot = w.screen()->grabWindow(0, g.x(), g.y(), g.width(), g.height());
    const bool ok = !shot.isNull() && shot.save(path, "PNG");
    std::fprintf(stderr, ok ? "wrote %s\n" : "cannot write %s\n", qPrintable(path));
    return ok;
}

/// The replays of the twelve-mission experiment's missions EA and BA: for each method the design of median L2
/// in EXPERIMENT, replayed on seed 1 in the replay view, at 60 s (the walls turn blue) and at 120 s; one
/// image per mission, the methods side by side, each panel the screen's pixels of the replay view. With
/// WARM (the warm-started designs' experiment), its DTF-2SO-seq, the recommended method, takes the place
/// of the cold one.
bool replays(dtf::ui::MainWindow& window, const QDir& out, const QString& experiment, const QString& warm) {
    bool ok = true;
    // Each column: a method's designs, and the experiment they are in.
    const std::vector<std::pair<QString, QString>> columns{
        {QStringLiteral("mo"), experiment},
        {QStringLiteral("2so"), experiment},
        {QStringLiteral("2so-seq"), warm.isEmpty() ? experiment : warm},
        {QStringLiteral("manual"), experiment}};
    for (const QString& mission : {QStringLiteral("EA"), QStringLiteral("BA")}) {
        std::vector<std::vector<QPixmap>> panels(2); // at 60 s, at 120 s
        QStringList labels;
        for (const auto& [method, root] : columns) {
            // The median design: the middle one (the lower middle of an even count) by fresh-seed L2.
            std::vector<std::pair<double, QString>> designs;
            const QDir dir(root + QStringLiteral("/runs/%1/%2").arg(mission, method));
            for (const QString& d : dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
                try {
                    const auto r = dtf::core::RunFolder(dir.filePath(d).toStdString()).result();
                    designs.emplace_back(r.score.l2, dir.filePath(d));
                } catch (const std::exception&) { // not finished
                }
            }
            std::sort(designs.begin(), designs.end());
            if (designs.empty() || !window.openRunResult(designs[(designs.size() - 1) / 2].second, 1)) {
                std::fprintf(stderr, "no finished design of %s on %s\n", qPrintable(method),
                             qPrintable(mission));
                ok = false;
                continue;
            }
            const auto& [l2, folder] = designs[(designs.size() - 1) / 2];
            window.showTab(2);
            dtf::ui::ReplayView* replay = window.replayView();
            replay->setTrails(true);
            const dtf::core::DesignSettings settings = dtf::core::RunFolder(folder.toStdString()).settings();
            labels << QStringLiteral("%1, %2 (median of %3): L2 %4, replay seed 1")
                          .arg(QString::fromStdString(
                                   dtf::core::methodLabel(settings.method, settings.warmStart)),
                               QFileInfo(folder).fileName())
                          .arg(designs.size())
                          .arg(l2, 0, 'f', 2);
            for (int k = 0; k < 2; ++k) {
                replay->setFrame(replay->frameAtStep(k == 0 ? 600 : 1200));
                QTest::qWait(600);
                const QPoint at = replay->mapToGlobal(QPoint(0, 0));
                panels[static_cast<std::size_t>(k)].push_back(
                    replay->screen()->grabWindow(0, at.x(), at.y(), replay->width(), replay->height()));
            }
        }
        if (panels[0].empty()) {
            continue;
        }
        // 4 columns x 2 rows, each panel scaled to 560 px wide, a line of text above each.
        constexpr int kWidth = 560, kText = 22;
        const int h = panels[0][0].scaledToWidth(kWidth, Qt::SmoothTransformation).height();
        QPixmap sheet(kWidth * static_cast<int>(panels[0].size()), 2 * (h + kText));
        sheet.fill(Qt::white);
        QPainter p(&sheet);
        for (int k = 0; k < 2; ++k) {
            for (std::size_t m = 0; m < panels[static_cast<std::size_t>(k)].size(); ++m) {
                const int x = static_cast<int>(m) * kWidth, y = k * (h + kText);
                p.drawText(
                    QRect(x + 6, y, kWidth - 12, kText), Qt::AlignVCenter,
                    QStringLiteral("%1 s: %2").arg(k == 0 ? 60 : 120).arg(labels[static_cast<int>(m)]));
                p.drawPixmap(
                    x, y + kText,
                    panels[static_cast<std::size_t>(k)][m].scaledToWidth(kWidth, Qt::SmoothTransformation));
            }
        }
        p.end();
        const QString path = out.filePath(QStringLiteral("replay-%1.png").arg(mission));
        const bool saved = sheet.save(path, "PNG");
        std::fprintf(stderr, saved ? "wrote %s\n" : "cannot write %s\n", qPrintable(path));
        ok = saved && ok;
    }
    return ok;
}
/// A mission of one's own: the example made with the editor alone, in the arena mode (the stripe selected
/// with its handles, the cue's blocks selected, the arena at 40 s); then a smoke design of DTF-2SO-seq on it
/// from the run panel, replayed at 0 s (the start disc), 40 s (the cue) and 120 s.
bool ownMission(dtf::ui::MainWindow& window, const QDir& out) {
    bool ok = window.openFile(QStringLiteral(DTF_BUNDLED_MISSIONS "/examples/WG.json"));
    window.showTab(0);
    dtf::ui::DemonstrationEditor* editor = window.editor();
    editor->setArenaMode(true);
    editor->scene()->selectPatch(2);
    editor->scene()->selectBlocks({8, 9, 10, 11, 12, 13, 14, 15});
    editor->timeline()->setTime(40.0);
    editor->view()->fitToWindow();
    window.statusBar()->showMessage(
        QStringLiteral("patch 3 (black stripe): drag to move, the corners to resize, "
                       "the knob to turn"));
    ok = shoot(window, out.filePath(QStringLiteral("arena-editor.png"))) && ok;

    QTemporaryDir runs;
    dtf::ui::RunPanel* panel = window.runPanel();
    panel->setRunsRoot(runs.path());
    dtf::core::DesignSettings s = panel->settings();
    s.method = dtf::core::DesignMethod::TwoSoSeq;
    s.budget = {2, 300, 2, 2, 2};
    s.seed = 1;
    panel->setSettings(s);
    window.showTab(1);
    QSignalSpy finished(panel, &dtf::ui::RunPanel::runFinished);
    const QString folder = panel->start();
    ok = !folder.isEmpty() && QTest::qWaitFor([&] { return finished.count() > 0; }, 600000) && ok;
    if (!ok || !window.openRunResult(folder, 1)) {
        std::fprintf(stderr, "no finished design on the example mission\n");
        return false;
    }
    window.showTab(2);
    dtf::ui::ReplayView* replay = window.replayView();
    replay->setTrails(true);
    std::vector<QPixmap> panels;
    const std::vector<int> steps = {0, 410, 1200}; // the colours of 40 s show from the step after it
    for (int step : steps) {
        replay->setFrame(replay->frameAtStep(step));
        QTest::qWait(600);
        const QPoint at = replay->mapToGlobal(QPoint(0, 0));
        panels.push_back(replay->screen()->grabWindow(0, at.x(), at.y(), replay->width(), replay->height()));
    }
    constexpr int kWidth = 560, kText = 22;
    // Each panel whole, in a box of one size (the replay's width may change with its status line).
    int h = 0;
    for (const QPixmap& shot : panels) {
        h = std::max(h, shot.scaledToWidth(kWidth, Qt::SmoothTransformation).height());
    }
    QPixmap sheet(kWidth * static_cast<int>(panels.size()), h + kText);
    sheet.fill(Qt::white);
    QPainter p(&sheet);
    const QStringList labels = {QStringLiteral("0 s: the start disc, faintly"),
                                QStringLiteral("41 s: the left walls blue (the cue)"),
                                QStringLiteral("120 s: G's demonstrations")};
    for (std::size_t k = 0; k < panels.size(); ++k) {
        const int x = static_cast<int>(k) * kWidth;
        p.drawText(QRect(x + 6, 0, kWidth - 12, kText), Qt::AlignVCenter,
                   QStringLiteral("DTF-2SO-seq on WG, smoke budget, replay seed 1 · ") +
                       labels[static_cast<int>(k)]);
        const QPixmap fitted = panels[k].scaled(kWidth, h, Qt::KeepAspectRatio, Qt::SmoothTransformation);
        p.drawPixmap(x + (kWidth - fitted.width()) / 2, kText, fitted);
    }
    p.end();
    const QString path = out.filePath(QStringLiteral("replay-own-mission.png"));
    const bool saved = sheet.save(path, "PNG");
    std::fprintf(stderr, saved ? "wrote %s\n" : "cannot write %s\n", qPrintable(path));
    return saved && ok;
}
} // namespace

/// The run list of RUNS filtered to DTF-2SO-seq on EA and sorted by L2, and its best design scored on 100
/// seeds, at each of the two window sizes users tried.
bool runList(dtf::ui::MainWindow& window, const QDir& out, const QString& runs) {
    bool ok = true;
    dtf::ui::RunPanel* panel = window.runPanel();
    panel->setRunsRoot(QDir(runs).absolutePath());
    window.showTab(1);
    dtf::ui::RunList* list = panel->runList();
    panel->missionFilter()->setCurrentIndex(panel->missionFilter()->findData(QStringLiteral("EA")));
    panel->methodFilter()->setCurrentIndex(panel->methodFilter()->findData(QStringLiteral("DTF-2SO-seq")));
    list->sortByColumn(dtf::ui::RunList::L2Column, Qt::AscendingOrder);
    const QString best = list->visibleFolders().value(0);
    list->selectFolder(best);
    QSignalSpy scored(panel->evaluation(), &dtf::ui::EvaluationPanel::evaluationFinished);
    for (const QSize size : {QSize(1280, 800), QSize(1600, 1000)}) {
        window.resize(size);
        panel->details()->setCurrentIndex(0);
        const QString w = QString::number(size.width());
        ok = shoot(window, out.filePath(QStringLiteral("runs-filtered-%1.png").arg(w))) && ok;
        if (scored.isEmpty()) {
            panel->evaluation()->setSeedCount(100);
            QTest::mouseClick(panel->evaluateButton(), Qt::LeftButton);
            ok = QTest::qWaitFor([&] { return scored.count() > 0; }, 1800000) && ok;
        } else {
            panel->details()->setCurrentIndex(1);
        }
        ok = shoot(window, out.filePath(QStringLiteral("evaluate-%1.png").arg(w))) && ok;
    }
    return ok;
}

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("dtf-studio"));
    QApplication::setApplicationName(QStringLiteral("DTF Studio screenshots"));
    QStandardPaths::setTestModeEnabled(true); // none of the user's settings or recovery files
    QSettings().clear();                      // and the same first start every time
    const bool replaysOnly =
        (argc == 4 || argc == 5) && QString::fromLocal8Bit(argv[2]) == QLatin1String("--replays");
    const bool committedOnly = argc == 4 && QString::fromLocal8Bit(argv[2]) == QLatin1String("--committed");
    const bool runListOnly = argc == 4 && QString::fromLocal8Bit(argv[2]) == QLatin1String("--run-list");
    if (argc != 2 && argc != 3 && !replaysOnly && !committedOnly && !runListOnly) {
        std::fprintf(stderr, "usage: dtf-studio-screenshots FOLDER [EXPERIMENT | --controllers | --runs | "
                             "--own-mission | --first-start | --replays EXPERIMENT [WARM] | --committed RUNS "
                             "| --run-list RUNS]\n");
        return 2;
    }
    const QDir out(QString::fromLocal8Bit(argv[1]));
    const bool controllersOnly =
        argc == 3 && QString::fromLocal8Bit(argv[2]) == QLatin1String("--controllers");
    const bool runsOnly = argc == 3 && QString::fromLocal8Bit(argv[2]) == QLatin1String("--runs");
    dtf::ui::MainWindow window(QStringLiteral(DTF_BUNDLED_MISSIONS));
    window.setPrompts(
        [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Discard; },
        [](const QString&, const QString&) {});
    window.resize(1360, 860);
    window.move(0, 0);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window) ||
        !window.openFile(QStringLiteral(DTF_BUNDLED_MISSIONS "/AB.json"))) {
        return 1;
    }
    if (replaysOnly) {
        return replays(window, out, QString::fromLocal8Bit(argv[3]),
                       argc == 5 ? QString::fromLocal8Bit(argv[4]) : QString())
                   ? 0
                   : 1;
    }
    if (runListOnly) {
        return runList(window, out, QString::fromLocal8Bit(argv[3])) ? 0 : 1;
    }
    if (argc == 3 && QString::fromLocal8Bit(argv[2]) == QLatin1String("--own-mission")) {
        return ownMission(window, out) ? 0 : 1;
    }
    if (argc == 3 && QString::fromLocal8Bit(argv[2]) == QLatin1String("--first-start")) {
        // The design settings as a first start shows them: the recommended method chosen, as it races.
        window.showTab(1);
        return shoot(window, out.filePath(QStringLiteral("runs-first-start.png"))) ? 0 : 1;
    }
    if (committedOnly) {
        // The committed designs listed as they are (mission, state, score, seeds), and the question a
        // design started with unsaved edits asks, as the program asks it (its own dialog).
        bool ok = true;
        dtf::ui::RunPanel* panel = window.runPanel();
        const QDir runs(QString::fromLocal8Bit(argv[3]));
        panel->setRunsRoot(runs.absolutePath());
        window.showTab(1);
        const QString folder = runs.absoluteFilePath(QStringLiteral("EA/2so-seq/design-1"));
        panel->runList()->selectFolder(folder);
        panel->openRun(folder);
        ok = shoot(window, out.filePath(QStringLiteral("runs-committed.png"))) && ok;
        dtf::ui::MissionDocument* doc = window.document();
        std::vector<dtf::sim::Vec2> moved = doc->robots(0, 0);
        moved[0].x += 0.05;
        doc->undoStack()->push(new dtf::ui::MoveRobots(doc, 0, 0, moved, QStringLiteral("move")));
        window.setPrompts({}, {}); // the program's own dialogs
        QTimer::singleShot(300, [&] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                ok = shoot(*box, out.filePath(QStringLiteral("unsaved-edits.png"))) && ok;
                box->button(QMessageBox::Cancel)->click();
            } else {
                std::fprintf(stderr, "no question about unsaved edits\n");
                ok = false;
            }
        });
        ok = panel->start().isEmpty() && ok; // cancelled: nothing started
        return ok ? 0 : 1;
    }
    // The state diagrams of the controllers kept in FOLDER/controllers/ (a 4-state DTF-MO machine, ...).
    bool ok = true;
    for (const QFileInfo& f : QDir(out.filePath(QStringLiteral("controllers")))
                                  .entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
        try {
            const auto c = dtf::core::ControllerDescription::load(f.absoluteFilePath().toStdString());
            window.controllerView()->setController(c, f.completeBaseName());
            window.showTab(3);
            ok = shoot(window, out.filePath(QStringLiteral("controller-%1.png").arg(f.completeBaseName()))) &&
                 ok;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s: %s\n", qPrintable(f.absoluteFilePath()), e.what());
            ok = false;
        }
    }
    if (controllersOnly) {
        return ok ? 0 : 1;
    }
    if (runsOnly) {
        // The run list with its harder cases: a manual run of a mission saved outside missions/ (the
        // bundled machines, marked "(edited)" when it is not the bundled mission), a run of the bundled
        // one, and a run that failed (listed with its reason, not as resumable); then their figures.
        QTemporaryDir runs;
        dtf::ui::RunPanel* panel = window.runPanel();
        panel->setRunsRoot(runs.path() + QStringLiteral("/runs"));
        const QString copy = runs.filePath(QStringLiteral("my-missions/DE-edited.json"));
        QDir().mkpath(QFileInfo(copy).absolutePath());
        dtf::core::Mission edited = dtf::core::MissionFile::load(DTF_BUNDLED_MISSIONS "/DE.json");
        edited.subMissions[0].demonstrations.pop_back();
        dtf::core::MissionFile::save(edited, copy.toStdString());
        window.openFile(copy);
        window.showTab(1);
        dtf::core::DesignSettings s = panel->settings();
        s.method = dtf::core::DesignMethod::Manual;
        panel->setSettings(s);
        QSignalSpy finished(panel, &dtf::ui::RunPanel::runFinished);
        panel->start();
        ok = QTest::qWaitFor([&] { return finished.count() > 0; }, 120000) && ok;
        dtf::core::DesignSettings b = s;
        b.missionPath = DTF_BUNDLED_MISSIONS "/DE.json";
        b.baselineFolder.clear();
        for (std::uint64_t seed : {1, 2}) {
            b.seed = seed;
            dtf::core::DemonstrationDesign::create(
                (runs.path() + QStringLiteral("/runs/DE-bundled-%1").arg(seed)).toStdString(), b,
                dtf::core::MissionFile::load(b.missionPath))
                .run();
        }
        b.baselineFolder = (runs.path() + QStringLiteral("/moved-away")).toStdString();
        try {
            dtf::core::DemonstrationDesign::create(
                (runs.path() + QStringLiteral("/runs/DE-failed")).toStdString(), b,
                dtf::core::MissionFile::load(b.missionPath))
                .run();
        } catch (const std::exception&) { // the failure the list shows
        }
        panel->runList()->refresh();
        for (int c = 0; c < panel->runList()->columnCount(); ++c) {
            panel->runList()->resizeColumnToContents(c);
        }
        panel->runList()->selectFolder(runs.path() + QStringLiteral("/runs/DE-failed"));
        ok = shoot(window, out.filePath(QStringLiteral("runs-failed-and-edited.png"))) && ok;
        ok = window.figureBrowser()->openExperiment(panel->runsRoot()) && ok;
        window.showTab(4);
        ok = shoot(window, out.filePath(QStringLiteral("figures-of-runs.png"))) && ok;
        return ok ? 0 : 1;
    }
    window.showTab(0);
    dtf::ui::DemonstrationEditor* editor = window.editor();
    editor->view()->fitToWindow();
    ok = shoot(window, out.filePath(QStringLiteral("editor-AB.png"))) && ok;

    // Sub-mission B with the walls after 60 s, A's demonstrations faintly, five robots selected and dragged.
    editor->setCurrent(1, 2);
    editor->actions().showGhosts->setChecked(true);
    editor->scene()->setGhostsVisible(true);
    editor->scene()->selectRobots({0, 1, 2, 3, 4});
    editor->scene()->nudgeSelection({0.0, -0.05});
    window.statusBar()->showMessage(QStringLiteral("5 robots selected; moved 5 cm down (Ctrl+Z undoes)"));
    ok = shoot(window, out.filePath(QStringLiteral("editor-AB-sub-mission-B.png"))) && ok;
    window.document()->undoStack()->undo();
    editor->setCurrent(0, 0);

    // A smoke design of DTF-MO on AB, shot mid-run, once its first learned iteration is in.
    QTemporaryDir runs;
    dtf::ui::RunPanel* panel = window.runPanel();
    panel->setRunsRoot(runs.path());
    dtf::core::DesignSettings s = panel->settings();
    s.method = dtf::core::DesignMethod::Mo;
    s.budget = dtf::core::DesignBudget::smoke();
    s.budget.iterations = 3;
    s.seed = 1;
    panel->setSettings(s);
    window.showTab(1);
    QSignalSpy finished(panel, &dtf::ui::RunPanel::runFinished);
    const QString folder = panel->start();
    ok = QTest::qWaitFor(
             [&] {
                 return panel->convergence()->iterationCount() >= 2 &&
                        panel->progressText().contains(QStringLiteral("race step"));
             },
             120000) &&
         ok;
    ok = shoot(window, out.filePath(QStringLiteral("runs-mid-run.png"))) && ok;
    ok = QTest::qWaitFor([&] { return finished.count() > 0; }, 300000) && ok;
    panel->runList()->selectFolder(folder);
    ok = shoot(window, out.filePath(QStringLiteral("runs-finished.png"))) && ok;

    // Its replay at 60 s, with trails and the demonstrations of sub-mission A; then its state diagram.
    if (window.openRunResult(folder, 1)) {
        window.showTab(2);
        dtf::ui::ReplayView* replay = window.replayView();
        replay->setTrails(true);
        replay->setFrame(replay->frameAtStep(600));
        ok = shoot(window, out.filePath(QStringLiteral("replay-60s.png"))) && ok;
        // The state diagram of a switched controller with more to see: the DTF-2SO design of the smoke
        // experiment with the most states, when there is one.
        if (argc == 3) {
            QString best;
            int most = 0;
            for (int n = 1; n <= 3; ++n) {
                const QString f =
                    QString::fromLocal8Bit(argv[2]) + QStringLiteral("/runs/DE/2so/design-%1").arg(n);
                try {
                    const auto c = dtf::core::RunFolder(f.toStdString()).result().controller;
                    const int states =
                        static_cast<int>(c.first.states.size() + (c.second ? c.second->states.size() : 0));
                    if (states > most) {
                        most = states;
                        best = f;
                    }
                } catch (const std::exception&) {
                }
            }
            if (!best.isEmpty()) {
                window.openRunResult(best, 1);
            }
        }
        window.showTab(3);
        ok = shoot(window, out.filePath(QStringLiteral("controller.png"))) && ok;
    } else {
        ok = false;
    }

    // The figures of a smoke experiment, one of each kind.
    if (argc == 3 && window.figureBrowser()->openExperiment(QString::fromLocal8Bit(argv[2]))) {
        window.showTab(4);
        dtf::ui::FigureBrowser* figures = window.figureBrowser();
        for (const char* kind : {"l2-boxplot", "weights-", "scatter-", "convergence-"}) {
            for (int i = 0; i < figures->figureCount(); ++i) {
                if (figures->figureName(i).startsWith(QLatin1String(kind)) &&
                    (figures->figureName(i) == QLatin1String("l2-boxplot") ||
                     figures->figureName(i).endsWith(QLatin1String("DE")))) {
                    figures->showFigure(i);
                    QString name = figures->figureName(i);
                    ok = shoot(window, out.filePath(QStringLiteral("figure-%1.png").arg(name))) && ok;
                    break;
                }
            }
        }
    }
    return ok ? 0 : 1;
}
