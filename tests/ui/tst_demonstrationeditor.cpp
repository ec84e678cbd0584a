// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The demonstration editor, driven through its real widgets with synthetic mouse and key events (offscreen):
// drags, refused drops, rubber bands, undo, mirror and scatter, save and load, bad files, and the recovery
// file, including after the program is killed.

#include "core/mission/MissionFile.h"
#include "core/mission/PatchEdits.h"
#include "core/mission/RobotPlacement.h"
#include "ui/MainWindow.h"
#include "ui/arena/ArenaItem.h"
#include "ui/arena/RobotItem.h"
#include "ui/document/FileDialogs.h"
#include "ui/document/MissionDocument.h"
#include "ui/document/StudioSettings.h"
#include "ui/editor/ArenaPanel.h"
#include "ui/editor/ArenaScene.h"
#include "ui/editor/ArenaView.h"
#include "ui/editor/DemonstrationEditor.h"
#include "ui/editor/FeaturePanel.h"
#include "ui/editor/MissionBrowser.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QMimeData>
#include <QMouseEvent>
#include <QProcess>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <QWindow>

#include <csignal>
#include <memory>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace dtf;
using dtf::ui::MainWindow;

namespace {

const QString kMissions = QStringLiteral(DTF_MISSIONS_DIR);

/// Sends a mouse event to the arena view's viewport at a point of the arena (metres).
void mouse(ui::ArenaView* view, QEvent::Type type, sim::Vec2 at, Qt::MouseButtons held,
           Qt::KeyboardModifiers modifiers = {}) {
    const QPoint local = view->mapFromScene(ui::toScene(at));
    const QPointF global = view->viewport()->mapToGlobal(QPointF(local));
    const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
    QMouseEvent e(type, QPointF(local), global, button, held, modifiers);
    QApplication::sendEvent(view->viewport(), &e);
}

/// A drag with the left button from `from` to `to` in `moves` mouse moves.
void drag(ui::ArenaView* view, sim::Vec2 from, sim::Vec2 to, int moves = 8,
          Qt::KeyboardModifiers modifiers = {}) {
    mouse(view, QEvent::MouseButtonPress, from, Qt::LeftButton, modifiers);
    for (int i = 1; i <= moves; ++i) {
        mouse(view, QEvent::MouseMove, from + (to - from) * (static_cast<double>(i) / moves), Qt::LeftButton,
              modifiers);
    }
    mouse(view, QEvent::MouseButtonRelease, to, Qt::NoButton, modifiers);
}

double nearestOther(const std::vector<sim::Vec2>& robots, std::size_t i) {
    double best = 1e9;
    for (std::size_t j = 0; j < robots.size(); ++j) {
        if (j != i) {
            best = std::min(best, (robots[j] - robots[i]).length());
        }
    }
    return best;
}

/// The window on a copy of a shipped mission in a temporary folder, shown, with prompts answered by the
/// test: questions get `answer`, messages go to `told`.
struct Studio {
    QTemporaryDir dir;
    QString file;
    std::unique_ptr<MainWindow> window;
    QStringList told;
    QMessageBox::StandardButton answer = QMessageBox::Discard;

    explicit Studio(const QString& mission = QStringLiteral("AB.json")) {
        file = dir.filePath(mission);
        QFile::copy(kMissions + '/' + mission, file);
        QFile::setPermissions(file, QFile::ReadOwner | QFile::WriteOwner);
        window = std::make_unique<MainWindow>(kMissions);
        window->setPrompts(
            [this](const QString&, const QString&, QMessageBox::StandardButtons) { return answer; },
            [this](const QString& title, const QString& text) { told << title + ": " + text; });
        window->resize(1280, 820);
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        QVERIFY(window->openFile(file));
        QApplication::processEvents();
        view()->fitToWindow();
    }
    ui::DemonstrationEditor* editor() const { return window->editor(); }
    ui::ArenaView* view() const { return editor()->view(); }
    ui::MissionDocument* doc() const { return window->document(); }
    std::vector<sim::Vec2> robots() const {
        return doc()->robots(editor()->currentSubMission(), editor()->currentDemonstration());
    }
};

void clearRecoveryFolder() {
    QDir dir(ui::RecoveryFile::folder());
    for (const QString& f : dir.entryList({QStringLiteral("session-*.json")}, QDir::Files)) {
        dir.remove(f);
    }
}

} // namespace

class TestDemonstrationEditor : public QObject {
    Q_OBJECT

private slots:
    void init() {
        clearRecoveryFolder();
        QSettings().clear();
        ui::settings::autosaveDelayMs.set(150);
    }

    void opensTheMissionToScale() {
        Studio s;
        QCOMPARE(s.doc()->subMissionCount(), 2);
        QCOMPARE(s.editor()->currentDemonstration(), 0);
        QCOMPARE(static_cast<int>(s.robots().size()), 20);
        // All 20 robots are items in the scene, where the document has them, and fitted in the view.
        const QRect visible = s.view()->viewport()->rect();
        for (int i = 0; i < 20; ++i) {
            ui::RobotItem* item = s.editor()->scene()->robotItem(i);
            QVERIFY(item != nullptr);
            QCOMPARE(ui::fromScene(item->pos()).x, s.robots()[static_cast<std::size_t>(i)].x);
            QVERIFY(visible.contains(s.view()->mapFromScene(item->pos())));
        }
        // To scale: the hexagon's width of 2 m and height of sqrt(3) m keep their ratio on screen.
        const QPoint left = s.view()->mapFromScene(ui::toScene({-1.0, 0.0}));
        const QPoint right = s.view()->mapFromScene(ui::toScene({1.0, 0.0}));
        const QPoint top = s.view()->mapFromScene(ui::toScene({0.0, std::sqrt(3.0) / 2}));
        const QPoint bottom = s.view()->mapFromScene(ui::toScene({0.0, -std::sqrt(3.0) / 2}));
        QVERIFY(std::abs(double(right.x() - left.x()) / (bottom.y() - top.y()) - 2.0 / std::sqrt(3.0)) <
                0.02);
        QVERIFY(s.window->windowTitle().startsWith(QStringLiteral("AB.json")));
        QVERIFY(!s.window->isWindowModified());
        // The browser lists the bundled composite missions (the paper's twelve and three more) and the five
        // sub-missions.
        QCOMPARE(s.window->browser()->paths(QStringLiteral("composite")).size(), 15);
        QCOMPARE(s.window->browser()->paths(QStringLiteral("sub-missions")).size(), 5);
    }

    void dragMovesARobotAndOneUndoPutsItBack() {
        Studio s;
        const std::vector<sim::Vec2> before = s.robots();
        const sim::Vec2 to{0.0, 0.45}; // on the white disc, clear of the group
        const int steps = s.doc()->undoStack()->count();
        drag(s.view(), before[0], to, 12);
        const std::vector<sim::Vec2> after = s.robots();
        QVERIFY2((after[0] - to).length() < 0.004, qPrintable(QString::number((after[0] - to).length())));
        for (std::size_t i = 1; i < 20; ++i) {
            QCOMPARE(after[i].x, before[i].x);
        }
        QCOMPARE(s.doc()->undoStack()->count(), steps + 1); // 12 mouse moves, one undo step
        QVERIFY(s.window->isWindowModified());
        // The title the window system shows marks the change (Qt puts "*" where the title has "[*]").
        QVERIFY2(s.window->windowHandle()->title().startsWith(QStringLiteral("AB.json*")),
                 qPrintable(s.window->windowHandle()->title()));
        // The item follows the document.
        QVERIFY((ui::fromScene(s.editor()->scene()->robotItem(0)->pos()) - to).length() < 0.004);
        s.doc()->undoStack()->undo();
        QCOMPARE(s.robots()[0].x, before[0].x);
        QCOMPARE(s.robots()[0].y, before[0].y);
        QVERIFY(!s.window->isWindowModified());
        QVERIFY2(!s.window->windowHandle()->title().contains(QLatin1Char('*')),
                 qPrintable(s.window->windowHandle()->title()));
    }

    void editingActsOnlyWhereTheDemonstrationIsShown() {
        // on the Replay, Runs and Controller tabs the editing actions, the undo history
        // and the edit toolbar's buttons are out of reach, so nothing changes a demonstration one cannot see.
        Studio s;
        const ui::DemonstrationEditor::Actions& a = s.editor()->actions();
        auto* toolbar = s.window->findChild<QToolBar*>(QStringLiteral("editToolBar"));
        auto* undo = s.window->findChild<QAction*>(QStringLiteral("undoAction"));
        QVERIFY(toolbar != nullptr && undo != nullptr);
        a.mirrorLeftRight->trigger(); // an edit, so that there is something to undo
        const std::vector<sim::Vec2> mirrored = s.robots();
        QVERIFY(a.mirrorLeftRight->isEnabled() && undo->isEnabled() && toolbar->isVisible());
        for (int tab : {1, 2, 3, 4}) {
            s.window->showTab(tab);
            QVERIFY2(!a.mirrorLeftRight->isEnabled() && !a.scatterDisc->isEnabled() &&
                         !a.remove->isEnabled() && !a.addRandom->isEnabled() && !a.selectAll->isEnabled(),
                     qPrintable(QString::number(tab)));
            QVERIFY(!undo->isEnabled());
            // Still there (a toolbar that comes and goes moves the tabs), but it does nothing.
            QVERIFY(toolbar->isVisible() && !toolbar->isEnabled());
            QAction* toolUndo = s.window->findChild<QAction*>(QStringLiteral("toolUndoAction"));
            QTest::mouseClick(toolbar->widgetForAction(toolUndo), Qt::LeftButton);
            a.mirrorUpDown->trigger(); // a disabled action does nothing
            QTest::keyClick(s.window.get(), Qt::Key_Z, Qt::ControlModifier);
            QCOMPARE(s.robots(), mirrored);
        }
        s.window->showTab(0);
        QVERIFY(a.mirrorLeftRight->isEnabled() && undo->isEnabled() && toolbar->isVisible() &&
                toolbar->isEnabled());
        undo->trigger();
        QVERIFY(s.robots() != mirrored);
    }

    void shortcutsUsersReachFor() {
        // Ctrl+Y redoes as well as the platform's redo; Save as has Ctrl+Shift+S.
        Studio s;
        auto* redo = s.window->findChild<QAction*>(QStringLiteral("redoAction"));
        auto* saveAs = s.window->findChild<QAction*>(QStringLiteral("saveAsAction"));
        QVERIFY(redo != nullptr && saveAs != nullptr);
        QVERIFY(redo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Y)));
        QVERIFY(saveAs->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)));
        const std::vector<sim::Vec2> before = s.robots();
        s.editor()->actions().mirrorLeftRight->trigger();
        const std::vector<sim::Vec2> after = s.robots();
        s.doc()->undoStack()->undo();
        QCOMPARE(s.robots(), before);
        QTest::keyClick(s.window.get(), Qt::Key_Y, Qt::ControlModifier);
        QCOMPARE(s.robots(), after);
    }

    void fileDialogsOpenInTheLastFolderUsed() {
        // a file dialog opens where the user last chose a file, across dialogs and
        // sessions; the first time, in the bundled missions.
        Studio s;
        auto* open = s.window->findChild<QAction*>(QStringLiteral("openAction"));
        QVERIFY(open != nullptr);
        const auto dialogFolder = [&] {
            QString seen;
            QTimer::singleShot(200, [&seen] {
                if (auto* d = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
                    seen = d->directory().absolutePath();
                    d->reject();
                }
            });
            open->trigger();
            return seen;
        };
        QCOMPARE(dialogFolder(), QDir(kMissions).absolutePath());
        ui::FileDialogs::remember(s.file, false); // as choosing the studio's own copy would
        QCOMPARE(dialogFolder(), QDir(s.dir.path()).absolutePath());
        QCOMPARE(ui::settings::lastFolder.get(), QDir(s.dir.path()).absolutePath());
    }

    void dropOntoAnotherRobotIsRefused() {
        Studio s(QStringLiteral("CD.json")); // made placements: no overlaps to begin with
        const std::vector<sim::Vec2> before = s.robots();
        drag(s.view(), before[0], before[5]);
        const std::vector<sim::Vec2> after = s.robots();
        QVERIFY(nearestOther(after, 0) >= 0.07 - 1e-9);
        QVERIFY((after[0] - before[5]).length() < 0.08); // at the nearest free place, beside robot 6
        QVERIFY2(s.window->statusBar()->currentMessage().contains(QStringLiteral("onto robot")),
                 qPrintable(s.window->statusBar()->currentMessage()));
    }

    void dropOutsideTheArenaIsRefused() {
        Studio s(QStringLiteral("CD.json"));
        const std::vector<sim::Vec2> before = s.robots();
        drag(s.view(), before[3], {1.4, 0.3});
        const std::vector<sim::Vec2> after = s.robots();
        QVERIFY(s.doc()->arena().contains(after[3], 0.035 - 1e-9));
        QVERIFY(nearestOther(after, 3) >= 0.07 - 1e-9);
        QVERIFY2(s.window->statusBar()->currentMessage().contains(QStringLiteral("outside the arena")),
                 qPrintable(s.window->statusBar()->currentMessage()));
        QVERIFY(core::placementProblem(s.doc()->arena(), after).empty());
    }

    void rubberBandSelectsAndTheGroupMovesAsOneStep() {
        Studio s(QStringLiteral("CD.json"));
        s.editor()->addEmptyDemonstration(); // the 5 x 4 grid at the centre, 10 cm apart
        QCOMPARE(s.editor()->currentDemonstration(), s.doc()->demonstrationCount(0) - 1);
        const std::vector<sim::Vec2> before = s.robots();
        // A rubber band from the floor around the top two rows (y = 0.15 and 0.05).
        drag(s.view(), {-0.32, 0.22}, {0.32, 0.0}, 6);
        const std::vector<int> selected = s.editor()->scene()->selectedRobots();
        QCOMPARE(selected, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
        // Dragged by one of them: ten robots move together, one undo step.
        const int steps = s.doc()->undoStack()->count();
        drag(s.view(), before[2], before[2] + sim::Vec2{0.0, 0.3}, 10);
        QCOMPARE(s.doc()->undoStack()->count(), steps + 1);
        for (std::size_t i = 0; i < 20; ++i) {
            const double dy = s.robots()[i].y - before[i].y;
            QVERIFY(std::abs(dy - (i < 10 ? 0.3 : 0.0)) < 0.004);
        }
        // Arrow keys nudge the selection by 1 cm.
        s.view()->setFocus();
        QTest::keyClick(s.view(), Qt::Key_Left);
        QVERIFY(std::abs(s.robots()[0].x - (before[0].x - 0.01)) < 1e-9);
        QVERIFY(std::abs(s.robots()[12].x - before[12].x) < 1e-12);
        s.doc()->undoStack()->undo();
        s.doc()->undoStack()->undo();
        for (std::size_t i = 0; i < 20; ++i) {
            QCOMPARE(s.robots()[i].y, before[i].y);
        }
    }

    void groupDragStopsAsAWholeAtTheWall() {
        Studio s(QStringLiteral("CD.json"));
        s.editor()->addEmptyDemonstration();
        s.editor()->actions().selectAll->trigger();
        QCOMPARE(s.editor()->scene()->selectedRobots().size(), std::size_t{20});
        const std::vector<sim::Vec2> before = s.robots();
        drag(s.view(), before[7], before[7] + sim::Vec2{0.0, 1.2}, 10); // far beyond the top wall
        const std::vector<sim::Vec2> after = s.robots();
        QVERIFY(core::placementProblem(s.doc()->arena(), after).empty());
        const double dy = after[0].y - before[0].y;
        QVERIFY(dy > 0.5 && dy < 1.2);
        for (std::size_t i = 0; i < 20; ++i) {
            QVERIFY(std::abs(after[i].y - before[i].y - dy) < 1e-9); // all by the same amount
        }
        QVERIFY(s.window->statusBar()->currentMessage().contains(QStringLiteral("outside the arena")));
    }

    void aGroupStoppedByARobotSaysSo() {
        Studio s(QStringLiteral("CD.json"));
        s.editor()->addEmptyDemonstration(); // rows at y = 0.15, 0.05, -0.05, -0.15, 10 cm apart
        const std::vector<sim::Vec2> before = s.robots();
        drag(s.view(), {-0.32, -0.1}, {0.32, -0.22}, 6); // a rubber band around the bottom row
        QCOMPARE(s.editor()->scene()->selectedRobots(), (std::vector<int>{15, 16, 17, 18, 19}));
        // Dragged far up: the row above stops the group long before the wall would.
        drag(s.view(), before[17], before[17] + sim::Vec2{0.0, 1.5}, 10);
        const QString said = s.window->statusBar()->currentMessage();
        QVERIFY2(said.contains(QStringLiteral("onto robot")), qPrintable(said));
        QVERIFY2(!said.contains(QStringLiteral("outside the arena")), qPrintable(said));
        QVERIFY(s.robots()[17].y - before[17].y < 0.03);
    }

    void fileErrorsCountRobotsAsTheEditorDoes() {
        Studio s;
        nlohmann::json bad = core::MissionFile::toJson(s.doc()->mission());
        bad["subMissions"][0]["demonstrations"][1]["robots"][4] = {3.0, 3.0}; // the editor's robot 5
        const QString path = s.dir.filePath(QStringLiteral("robot-outside.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray::fromStdString(bad.dump()));
        f.close();
        QVERIFY(!s.window->openFile(path));
        QCOMPARE(s.told.size(), 1);
        QVERIFY2(s.told[0].contains(QStringLiteral("robot 5 at")), qPrintable(s.told[0]));
    }

    void mirrorAndScatterKeepTwentyValidRobots() {
        Studio s(QStringLiteral("CD.json"));
        const auto valid = [&s] {
            return s.robots().size() == 20 && core::placementProblem(s.doc()->arena(), s.robots()).empty();
        };
        const std::vector<sim::Vec2> before = s.robots();
        QVERIFY(valid());
        s.editor()->actions().mirrorLeftRight->trigger();
        QVERIFY(valid());
        QCOMPARE(s.robots()[4].x, -before[4].x);
        s.editor()->actions().mirrorUpDown->trigger();
        QVERIFY(valid());
        QCOMPARE(s.robots()[4].y, -before[4].y);
        // Scatter in a disc drawn with the mouse: every robot inside it.
        s.editor()->actions().scatterDisc->trigger();
        drag(s.view(), {-0.4, 0.1}, {-0.4, 0.4}, 5);
        QVERIFY(valid());
        for (const sim::Vec2& p : s.robots()) {
            QVERIFY((p - sim::Vec2{-0.4, 0.1}).length() <= 0.3 + 0.004);
        }
        QCOMPARE(s.editor()->scene()->tool(), ui::ArenaScene::Tool::Select);
        // ... and in a polygon clicked corner by corner, closed by a double-click.
        s.editor()->actions().scatterPolygon->trigger();
        const std::vector<sim::Vec2> corners = {{0.1, -0.5}, {0.7, -0.5}, {0.7, 0.3}, {0.1, 0.3}};
        for (const sim::Vec2& c : corners) {
            mouse(s.view(), QEvent::MouseButtonPress, c, Qt::LeftButton);
            mouse(s.view(), QEvent::MouseButtonRelease, c, Qt::NoButton);
        }
        mouse(s.view(), QEvent::MouseButtonDblClick, corners.back(), Qt::LeftButton);
        QVERIFY(valid());
        for (const sim::Vec2& p : s.robots()) {
            QVERIFY(p.x >= 0.1 - 0.004 && p.x <= 0.7 + 0.004 && p.y >= -0.5 - 0.004 && p.y <= 0.3 + 0.004);
        }
        // A region too small for 20 robots is refused and changes nothing.
        const std::vector<sim::Vec2> kept = s.robots();
        core::Region tiny;
        tiny.centre = {0.0, 0.0};
        tiny.radius = 0.08;
        s.editor()->scatterIn(tiny);
        QCOMPARE(s.robots()[0].x, kept[0].x);
        QVERIFY(s.window->statusBar()->currentMessage().contains(QStringLiteral("Cannot scatter")));
        // A random demonstration is valid too; all of it undoes step by step back to the file.
        s.editor()->addRandomDemonstration();
        QVERIFY(valid());
        while (s.doc()->undoStack()->canUndo()) {
            s.doc()->undoStack()->undo();
        }
        QCOMPARE(s.doc()->demonstrationCount(0), 5);
        QCOMPARE(s.doc()->robots(0, 0)[4].x, before[4].x);
        QCOMPARE(s.doc()->robots(0, 0)[4].y, before[4].y);
    }

    void demonstrationsAreAddedRemovedAndReordered() {
        Studio s(QStringLiteral("CD.json"));
        const auto note = [&s](int d) {
            return s.doc()->mission().subMissions[0].demonstrations[static_cast<std::size_t>(d)].note;
        };
        const std::string first = note(0), second = note(1);
        s.editor()->setCurrent(0, 0);
        s.editor()->actions().moveDown->trigger();
        QCOMPARE(note(1), first);
        QCOMPARE(s.editor()->currentDemonstration(), 1);
        s.editor()->actions().addCopy->trigger();
        QCOMPARE(s.doc()->demonstrationCount(0), 6);
        QCOMPARE(s.editor()->currentDemonstration(), 2);
        s.editor()->actions().remove->trigger();
        s.editor()->actions().remove->trigger();
        QCOMPARE(s.doc()->demonstrationCount(0), 4);
        s.doc()->undoStack()->undo();
        s.doc()->undoStack()->undo();
        s.doc()->undoStack()->undo();
        s.doc()->undoStack()->undo();
        QCOMPARE(note(0), first);
        QCOMPARE(note(1), second);
        // The other sub-mission's demonstrations show faintly on demand: 5 x 20 ghosts.
        s.editor()->actions().showGhosts->setChecked(true);
        s.editor()->actions().showGhosts->trigger();
        s.editor()->actions().showGhosts->trigger();
        int ghosts = 0;
        for (QGraphicsItem* item : s.editor()->scene()->items()) {
            ghosts += item->type() == ui::RobotItem::Type && static_cast<ui::RobotItem*>(item)->isGhost();
        }
        QCOMPARE(ghosts, 100);
    }

    void layoutSessionAndSettingsAreRemembered() {
        QString file;
        {
            Studio s;
            file = QFileInfo(s.file).absoluteFilePath();
            s.editor()->actions().showGhosts->trigger(); // on
            s.window->resize(1100, 700);
            QVERIFY(s.window->close());
            QCOMPARE(ui::settings::recentFiles.get().value(0), file);
            QVERIFY(!ui::settings::mainWindowGeometry.get().isEmpty());
            // The next start (the same folder: the file is still there).
            MainWindow next(kMissions);
            next.show();
            QVERIFY(QTest::qWaitForWindowExposed(&next));
            QVERIFY(next.restoreLastSession());
            QCOMPARE(next.document()->filePath(), file);
            QCOMPARE(next.size(), QSize(1100, 700));
            QVERIFY(next.editor()->actions().showGhosts->isChecked());
            int ghosts = 0;
            for (QGraphicsItem* item : next.editor()->scene()->items()) {
                ghosts += item->type() == ui::RobotItem::Type && static_cast<ui::RobotItem*>(item)->isGhost();
            }
            QCOMPARE(ghosts, 100); // sub-mission B's five demonstrations behind sub-mission A
        }
    }

    void featurePanelFollowsTheEdits() {
        Studio s(QStringLiteral("CD.json"));
        ui::FeaturePanel* panel = s.editor()->featurePanel();
        QCOMPARE(panel->features().size(), std::size_t{80});
        QCOMPARE(panel->distances().size(), std::size_t{4});
        const std::vector<double> before = panel->features();
        drag(s.view(), s.robots()[0], {0.8, 0.0}); // into the right triangle
        QVERIFY(panel->features() != before);
        QCOMPARE(panel->features()[20], 1.0); // the largest right-triangle value: one robot inside it
        QVERIFY(panel->distanceText().contains(QStringLiteral("#2")));
    }

    void saveThenLoadGivesAnIdenticalMission() {
        Studio s;
        drag(s.view(), s.robots()[0], {0.0, 0.45});
        s.editor()->mirror(core::MirrorAxis::LeftRight);
        const nlohmann::json edited = core::MissionFile::toJson(s.doc()->mission());
        const QString out = s.dir.filePath(QStringLiteral("saved.json"));
        QVERIFY(s.window->saveAs(out));
        QVERIFY(!s.window->isWindowModified());
        QVERIFY(core::MissionFile::toJson(core::MissionFile::load(out.toStdString())) == edited);
        QVERIFY(s.window->openFile(out));
        QVERIFY(core::MissionFile::toJson(s.doc()->mission()) == edited);
        QVERIFY(s.window->windowTitle().startsWith(QStringLiteral("saved.json")));
    }

    void closingWithUnsavedChangesAsks() {
        Studio s;
        drag(s.view(), s.robots()[0], {0.0, 0.45});
        s.answer = QMessageBox::Cancel;
        QVERIFY(!s.window->close());
        QVERIFY(s.window->isVisible());
        QVERIFY(s.window->isWindowModified());
        s.answer = QMessageBox::Save;
        QVERIFY(s.window->close());
        QVERIFY(
            std::abs(
                core::MissionFile::load(s.file.toStdString()).subMissions[0].demonstrations[0].robots[0].y -
                0.45) < 0.004);
    }

    void aDroppedFileOpensAndAPairMakesANewMission() {
        Studio s;
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(kMissions + QStringLiteral("/CD.json"))});
        QDragEnterEvent enter(QPoint(400, 300), Qt::CopyAction, &mime, Qt::LeftButton, {});
        QApplication::sendEvent(s.window.get(), &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(400, 300), Qt::CopyAction, &mime, Qt::LeftButton, {});
        QApplication::sendEvent(s.window.get(), &drop);
        QTRY_COMPARE(QString::fromStdString(s.doc()->mission().name), QStringLiteral("CD"));
        QVERIFY(s.window->browser()
                    ->paths(QStringLiteral("opened"))
                    .contains(kMissions + QStringLiteral("/CD.json")));

        // D then E makes the shipped DE: the same sub-missions, demonstrations, times and walls.
        QVERIFY(s.window->newFromPair(kMissions + QStringLiteral("/D.json"),
                                      kMissions + QStringLiteral("/E.json")));
        const core::Mission shipped =
            core::MissionFile::load((kMissions + QStringLiteral("/DE.json")).toStdString());
        const nlohmann::json made = core::MissionFile::toJson(s.doc()->mission());
        const nlohmann::json want = core::MissionFile::toJson(shipped);
        QVERIFY(made.at("subMissions") == want.at("subMissions"));
        QVERIFY(made.at("arena") == want.at("arena"));
        QCOMPARE(made.at("duration").get<double>(), 120.0);
        QCOMPARE(s.doc()->displayName(), QStringLiteral("untitled"));
        QVERIFY(s.window->isWindowModified());
        QCOMPARE(s.editor()->currentDemonstration(), 0);
    }

    void badFilesShowTheLoadersMessageAndChangeNothing() {
        Studio s;
        drag(s.view(), s.robots()[0], {0.0, 0.45});
        const nlohmann::json edited = core::MissionFile::toJson(s.doc()->mission());
        ui::MissionDocument* const doc = s.doc();

        const QString malformed = s.dir.filePath(QStringLiteral("malformed.json"));
        QFile f(malformed);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format": "dtf-mission", "version": "1.0", "name": "X", "subMissions": [)");
        f.close();
        s.answer = QMessageBox::Discard; // would discard the edit, were the file opened
        QVERIFY(!s.window->openFile(malformed));
        QCOMPARE(s.told.size(), 1);
        QVERIFY2(s.told[0].contains(QStringLiteral("malformed.json")), qPrintable(s.told[0]));

        nlohmann::json newer = core::MissionFile::toJson(s.doc()->mission());
        newer["version"] = "2.0";
        const QString future = s.dir.filePath(QStringLiteral("future.json"));
        QFile g(future);
        QVERIFY(g.open(QIODevice::WriteOnly));
        g.write(QByteArray::fromStdString(newer.dump()));
        g.close();
        QVERIFY(!s.window->openFile(future));
        QCOMPARE(s.told.size(), 2);
        QVERIFY2(s.told[1].contains(QStringLiteral("future.json")) &&
                     s.told[1].contains(QStringLiteral("version")),
                 qPrintable(s.told[1]));

        // The edited document is still the one open, with its edit and unsaved.
        QCOMPARE(s.doc(), doc);
        QVERIFY(core::MissionFile::toJson(s.doc()->mission()) == edited);
        QVERIFY(s.window->isWindowModified());
    }

    void aSaveToAReadOnlyPlaceSaysSoAndStaysUnsaved() {
        Studio s;
        drag(s.view(), s.robots()[0], {0.0, 0.45});
        // /proc takes no new files, not even from root; a folder without write permission stops other users.
        QStringList places = {QStringLiteral("/proc/dtf-studio-test.json")};
        QTemporaryDir locked;
        if (::geteuid() != 0) {
            QFile::setPermissions(locked.path(), QFile::ReadOwner | QFile::ExeOwner);
            places << locked.filePath(QStringLiteral("AB.json"));
        }
        for (const QString& p : places) {
            s.told.clear();
            QVERIFY(!s.window->saveAs(p));
            QCOMPARE(s.told.size(), 1);
            QVERIFY2(s.told[0].contains(p) && s.told[0].contains(QStringLiteral("still unsaved")),
                     qPrintable(s.told[0]));
            QVERIFY(s.window->isWindowModified());
            QCOMPARE(s.doc()->filePath(), QFileInfo(s.file).absoluteFilePath());
        }
        QFile::setPermissions(locked.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    }

    void recoveryFileAppearsAfterAnEditAndGoesOnSave() {
        Studio s;
        QVERIFY(!s.window->recoveryFile().exists());
        drag(s.view(), s.robots()[0], {0.0, 0.45});
        QTRY_VERIFY_WITH_TIMEOUT(s.window->recoveryFile().exists(), 3000);
        // It holds the edit, not the file as saved, which is untouched.
        const auto pending = ui::RecoveryFile::pending();
        QCOMPARE(pending.size(), std::size_t{1});
        QVERIFY(std::abs(pending[0].mission.subMissions[0].demonstrations[0].robots[0].y - 0.45) < 0.004);
        QVERIFY(core::MissionFile::toJson(core::MissionFile::load(s.file.toStdString())) ==
                core::MissionFile::toJson(
                    core::MissionFile::load((kMissions + QStringLiteral("/AB.json")).toStdString())));
        QVERIFY(s.window->save());
        QVERIFY(!s.window->recoveryFile().exists());
    }

    void recoveryIsOfferedWhenTheProgramStartsAfterAKill() {
        // A second copy of this test program edits a mission, waits for its recovery file, and is killed.
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("AB.json"));
        QVERIFY(QFile::copy(kMissions + QStringLiteral("/AB.json"), file));
        // Started by hand, not by QProcess, so that after the kill it stays a zombie (not reaped) while this
        // program looks for recovery files: as after a real crash, until its parent reaps it.
        int out[2];
        QVERIFY(::pipe(out) == 0);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
        posix_spawn_file_actions_addclose(&actions, out[0]);
        const QByteArray program = QCoreApplication::applicationFilePath().toLocal8Bit();
        const QByteArray childEnv = "DTF_EDITOR_TEST_CHILD=" + file.toLocal8Bit();
        std::vector<QByteArray> envText{childEnv};
        for (char** e = environ; *e != nullptr; ++e) {
            envText.emplace_back(*e);
        }
        std::vector<char*> envp;
        for (QByteArray& e : envText) {
            envp.push_back(e.data());
        }
        envp.push_back(nullptr);
        char* argv[] = {const_cast<char*>(program.constData()), nullptr};
        pid_t pid = 0;
        QCOMPARE(posix_spawn(&pid, program.constData(), &actions, nullptr, argv, envp.data()), 0);
        posix_spawn_file_actions_destroy(&actions);
        ::close(out[1]);
        QByteArray said;
        char buffer[256];
        while (!said.contains('\n')) {
            const ssize_t n = ::read(out[0], buffer, sizeof buffer);
            QVERIFY2(n > 0, "the child ended before writing its recovery file");
            said.append(buffer, static_cast<qsizetype>(n));
        }
        ::close(out[0]);
        QCOMPARE(said.trimmed(), QByteArray("recovery file written"));
        QCOMPARE(::kill(pid, SIGKILL), 0);
        // Wait until it is a zombie: state Z in /proc/<pid>/stat, its exe link no longer readable.
        const QString stat = QStringLiteral("/proc/%1/stat").arg(pid);
        for (int i = 0; i < 500; ++i) {
            QFile f(stat);
            if (f.open(QIODevice::ReadOnly) && f.readAll().contains(") Z ")) {
                break;
            }
            QTest::qWait(10);
        }
        {
            QFile f(stat);
            QVERIFY(f.open(QIODevice::ReadOnly) && f.readAll().contains(") Z "));
        }
        QVERIFY(QFile::symLinkTarget(QStringLiteral("/proc/%1/exe").arg(pid)).isEmpty());
        QCOMPARE(::kill(pid, 0), 0); // a zombie still "exists" to kill()

        MainWindow window(kMissions);
        QStringList asked;
        window.setPrompts(
            [&asked](const QString&, const QString& text, QMessageBox::StandardButtons) {
                asked << text;
                return QMessageBox::Yes;
            },
            [](const QString&, const QString&) {});
        QVERIFY(window.offerRecovery());
        int status = 0;
        QCOMPARE(::waitpid(pid, &status, 0), pid); // reaped only now
        QVERIFY(WIFSIGNALED(status));
        QCOMPARE(asked.size(), 1);
        QVERIFY2(asked[0].contains(file), qPrintable(asked[0]));
        // The time it was kept is the user's local time, not the file's UTC stamp; the restored file is
        // listed with the opened ones.
        QVERIFY2(!asked[0].contains(QLatin1Char('Z') + QStringLiteral(".\n")) &&
                     !asked[0].contains(QStringLiteral("T0")) && !asked[0].contains(QStringLiteral("T1")) &&
                     !asked[0].contains(QStringLiteral("T2")),
                 qPrintable(asked[0]));
        QVERIFY(window.browser()->paths(QStringLiteral("opened")).contains(file));
        QVERIFY(window.document() != nullptr);
        QCOMPARE(window.document()->filePath(), file);
        QVERIFY(window.document()->isModified());
        QVERIFY(std::abs(window.document()->robots(0, 0)[0].y - 0.45) < 0.004);
        QCOMPARE(window.document()->mission().floor[0].radius(), 0.5); // and the arena's edit
        // The saved file is as it was; the recovery file is now this program's own.
        QVERIFY(core::MissionFile::load(file.toStdString()).subMissions[0].demonstrations[0].robots[0].y !=
                window.document()->robots(0, 0)[0].y);
        QVERIFY(window.recoveryFile().exists());
        QCOMPARE(ui::RecoveryFile::pending().size(),
                 std::size_t{1}); // (this process's own, which it offers to a later start)
        window.setPrompts(
            [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Discard; },
            [](const QString&, const QString&) {});
        window.close();
        QVERIFY(!window.recoveryFile().exists());
    }
};

/// The child of recoveryIsOfferedWhenTheProgramStartsAfterAKill: opens the mission, drags robot 1, resizes
/// the white disc in the arena mode, and waits to be killed once the recovery file is written.
static int editAndWaitToBeKilled(const QString& file) {
    MainWindow window(kMissions);
    window.resize(1280, 820);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window) || !window.openFile(file)) {
        return 1;
    }
    QApplication::processEvents();
    window.editor()->view()->fitToWindow();
    const auto& robots = window.document()->robots(0, 0);
    drag(window.editor()->view(), robots[0], {0.0, 0.45});
    window.editor()->setArenaMode(true);
    if (!window.editor()->arenaPanel()->reshapePatch(
            0, core::withRadius(window.document()->mission().floor[0], 0.5), QStringLiteral("Resize"))) {
        return 1;
    }
    if (!QTest::qWaitFor([&] { return window.recoveryFile().exists(); }, 10000)) {
        return 1;
    }
    std::fputs("recovery file written\n", stdout);
    std::fflush(stdout);
    for (;;) {
        QTest::qWait(1000);
    }
}

int main(int argc, char** argv) {
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) { // ctest gives it a screen of a given size
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("dtf-studio"));
    QApplication::setApplicationName(QStringLiteral("DTF Studio tests"));
    QStandardPaths::setTestModeEnabled(true); // settings and recovery files away from the user's own
    if (const QString child = qEnvironmentVariable("DTF_EDITOR_TEST_CHILD"); !child.isEmpty()) {
        ui::settings::autosaveDelayMs.set(150);
        return editAndWaitToBeKilled(child);
    }
    TestDemonstrationEditor test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_demonstrationeditor.moc"
