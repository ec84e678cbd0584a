// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The editor's arena mode, driven through its real widgets with synthetic mouse and key events (offscreen):
// floor patches added, moved, resized, turned, reshaped and deleted, with undo and redo; wall blocks
// recoloured from a time on and the cue dragged on the timeline; a start disc drawn and fixed poses dragged;
// refusals that name the patch, block or sub-mission; save and reopen; the features following the patches;
// new missions; the recovery file; the manual baseline refused for labels without machines; the example
// mission made with the editor alone, and designs of each racing method on it from the run panel.

#include "core/design/DemonstrationDesign.h"
#include "core/design/ManualBaseline.h"
#include "core/design/RunFolder.h"
#include "core/evaluation/Evaluation.h"
#include "core/mission/MissionFile.h"
#include "core/mission/MissionRules.h"
#include "core/mission/RobotPlacement.h"
#include "core/mission/WallPainting.h"
#include "ui/MainWindow.h"
#include "ui/arena/ArenaItem.h"
#include "ui/arena/StartItem.h"
#include "ui/document/MissionDocument.h"
#include "ui/document/StudioSettings.h"
#include "ui/editor/ArenaPanel.h"
#include "ui/editor/ArenaScene.h"
#include "ui/editor/ArenaView.h"
#include "ui/editor/DemonstrationEditor.h"
#include "ui/editor/FeaturePanel.h"
#include "ui/editor/MissionBrowser.h"
#include "ui/editor/WallTimeline.h"
#include "ui/replay/ReplayView.h"
#include "ui/runs/DesignSettingsForm.h"
#include "ui/runs/RunList.h"
#include "ui/runs/RunPanel.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMouseEvent>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include <array>
#include <fstream>
#include <memory>

using namespace dtf;
using dtf::ui::MainWindow;

namespace {

const QString kMissions = QStringLiteral(DTF_MISSIONS_DIR);

void mouse(ui::ArenaView* view, QEvent::Type type, sim::Vec2 at, Qt::MouseButtons held,
           Qt::KeyboardModifiers modifiers = {}) {
    const QPoint local = view->mapFromScene(ui::toScene(at));
    const QPointF global = view->viewport()->mapToGlobal(QPointF(local));
    const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
    QMouseEvent e(type, QPointF(local), global, button, held, modifiers);
    QApplication::sendEvent(view->viewport(), &e);
}

void drag(ui::ArenaView* view, sim::Vec2 from, sim::Vec2 to, int moves = 8,
          Qt::KeyboardModifiers modifiers = {}) {
    mouse(view, QEvent::MouseButtonPress, from, Qt::LeftButton, modifiers);
    for (int i = 1; i <= moves; ++i) {
        mouse(view, QEvent::MouseMove, from + (to - from) * (static_cast<double>(i) / moves), Qt::LeftButton,
              modifiers);
    }
    mouse(view, QEvent::MouseButtonRelease, to, Qt::NoButton, modifiers);
}

void click(ui::ArenaView* view, sim::Vec2 at, Qt::KeyboardModifiers modifiers = {}) {
    mouse(view, QEvent::MouseButtonPress, at, Qt::LeftButton, modifiers);
    mouse(view, QEvent::MouseButtonRelease, at, Qt::NoButton, modifiers);
}

/// Drags on a widget (the timeline) from x0 to x1 at height y.
void dragWidget(QWidget* w, QPoint from, QPoint to, int moves = 6) {
    QMouseEvent press(QEvent::MouseButtonPress, QPointF(from), w->mapToGlobal(QPointF(from)), Qt::LeftButton,
                      Qt::LeftButton, {});
    QApplication::sendEvent(w, &press);
    for (int i = 1; i <= moves; ++i) {
        const QPointF at = QPointF(from) + QPointF(to - from) * (static_cast<double>(i) / moves);
        QMouseEvent move(QEvent::MouseMove, at, w->mapToGlobal(at), Qt::NoButton, Qt::LeftButton, {});
        QApplication::sendEvent(w, &move);
    }
    QMouseEvent release(QEvent::MouseButtonRelease, QPointF(to), w->mapToGlobal(QPointF(to)), Qt::LeftButton,
                        Qt::NoButton, {});
    QApplication::sendEvent(w, &release);
}

/// Types into a line edit or spin box as a user would, then Enter.
void type(QWidget* w, const QString& text) {
    w->setFocus();
    QTest::keyClick(w, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(w, text);
    QTest::keyClick(w, Qt::Key_Return);
}

/// Chooses an entry of a combo box with the keyboard, as a user may (it emits activated).
/// A box that snaps back (a refused choice) ends the keys after as many as it has entries.
void choose(QComboBox* box, int index) {
    box->setFocus();
    for (int k = 0; k < box->count() && box->currentIndex() < index; ++k) {
        QTest::keyClick(box, Qt::Key_Down);
    }
    for (int k = 0; k < box->count() && box->currentIndex() > index; ++k) {
        QTest::keyClick(box, Qt::Key_Up);
    }
}

nlohmann::json withoutGenerator(nlohmann::json j) {
    j.erase("generator");
    return j;
}

struct Studio {
    QTemporaryDir dir;
    QString file;
    std::unique_ptr<MainWindow> window;
    QStringList told;

    explicit Studio(const QString& mission = QStringLiteral("AB.json")) {
        file = dir.filePath(QFileInfo(mission).fileName());
        QFile::copy(kMissions + '/' + mission, file);
        QFile::setPermissions(file, QFile::ReadOwner | QFile::WriteOwner);
        window = std::make_unique<MainWindow>(kMissions);
        window->setPrompts(
            [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Discard; },
            [this](const QString& title, const QString& text) { told << title + ": " + text; });
        window->resize(1280, 820);
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        QVERIFY(window->openFile(file));
        // The arena mode, by its tab beside "Demonstrations".
        auto* modes = editor()->findChild<QTabWidget*>();
        QVERIFY(modes != nullptr && modes->tabText(1) == QStringLiteral("Arena"));
        QTest::mouseClick(modes->tabBar(), Qt::LeftButton, {}, modes->tabBar()->tabRect(1).center());
        QApplication::processEvents();
        QVERIFY(editor()->arenaMode());
        view()->fitToWindow();
    }
    ui::DemonstrationEditor* editor() const { return window->editor(); }
    ui::ArenaView* view() const { return editor()->view(); }
    ui::ArenaScene* scene() const { return editor()->scene(); }
    ui::MissionDocument* doc() const { return window->document(); }
    const ui::ArenaPanel::Widgets& w() const { return editor()->arenaPanel()->widgets(); }
    const std::vector<sim::FloorPatch>& floor() const { return doc()->mission().floor; }
    int steps() const { return doc()->undoStack()->count(); }
    QString status() const { return window->statusBar()->currentMessage(); }
    sim::Vec2 blockPoint(int b) const { return ui::fromScene(scene()->arenaItem()->blockPoint(b)); }
};

void clearRecoveryFolder() {
    QDir dir(ui::RecoveryFile::folder());
    for (const QString& f : dir.entryList({QStringLiteral("session-*.json")}, QDir::Files)) {
        dir.remove(f);
    }
}

} // namespace

class TestArenaEditor : public QObject {
    Q_OBJECT

private slots:
    void init() {
        clearRecoveryFolder();
        QSettings().clear();
        ui::settings::autosaveDelayMs.set(150);
    }

    void aDiscIsAddedMovedResizedAndDeletedWithUndoAndRedo() {
        Studio s;
        QVERIFY(s.editor()->timeline()->isVisible());
        const std::vector<sim::FloorPatch> paper = s.floor();
        const int start = s.steps();
        // Add: the Disc button, then press at the centre and drag the radius.
        QTest::mouseClick(s.w().addDisc, Qt::LeftButton);
        QCOMPARE(s.scene()->tool(), ui::ArenaScene::Tool::DrawDisc);
        drag(s.view(), {0.3, -0.35}, {0.3, -0.15}, 6);
        QCOMPARE(s.floor().size(), std::size_t{4});
        const sim::FloorPatch added = s.floor()[3];
        QCOMPARE(added.kind(), sim::FloorPatch::Kind::Disc);
        QVERIFY((added.centre() - sim::Vec2{0.3, -0.35}).length() < 0.005);
        QVERIFY(std::abs(added.radius() - 0.2) < 0.005);
        QCOMPARE(s.steps(), start + 1);
        QCOMPARE(s.scene()->selectedPatch(), 3);
        QCOMPARE(s.w().patches->count(), 4);
        // Move: dragged from its inside, one undo step for the whole drag.
        drag(s.view(), added.centre(), added.centre() + sim::Vec2{-0.1, -0.05}, 10);
        QCOMPARE(s.steps(), start + 2);
        const sim::FloorPatch moved = s.floor()[3];
        QVERIFY((moved.centre() - (added.centre() + sim::Vec2{-0.1, -0.05})).length() < 0.004);
        QCOMPARE(moved.radius(), added.radius());
        // Resize: the handle on its rim.
        const sim::Vec2 rim = moved.centre() + sim::Vec2{moved.radius(), 0.0};
        drag(s.view(), rim, moved.centre() + sim::Vec2{0.25, 0.0}, 6);
        QCOMPARE(s.steps(), start + 3);
        const sim::FloorPatch resized = s.floor()[3];
        QVERIFY(std::abs(resized.radius() - 0.25) < 0.004);
        QVERIFY((resized.centre() - moved.centre()).length() < 1e-12);
        // Into the wall: it stops there, and the status bar names the patch and the problem.
        drag(s.view(), resized.centre(), resized.centre() + sim::Vec2{0.0, -1.0}, 10);
        QCOMPARE(s.steps(), start + 4);
        QVERIFY(!core::patchBreach(s.doc()->arena(), s.floor()[3]));
        QVERIFY(s.floor()[3].centre().y < resized.centre().y - 0.05);
        QVERIFY2(s.status().contains(QStringLiteral("patch 4 (disc 4) reaches outside the arena")),
                 qPrintable(s.status()));
        // Delete.
        QTest::mouseClick(s.w().remove, Qt::LeftButton);
        QCOMPARE(s.floor().size(), std::size_t{3});
        QCOMPARE(s.steps(), start + 5);
        // Undo each step, back to the file; redo them all.
        QUndoStack* undo = s.doc()->undoStack();
        undo->undo();
        QVERIFY(s.floor()[3] != resized && s.floor().size() == 4);
        undo->undo();
        QVERIFY(s.floor()[3] == resized);
        undo->undo();
        QVERIFY(s.floor()[3] == moved);
        undo->undo();
        QVERIFY(s.floor()[3] == added);
        undo->undo();
        QVERIFY(s.floor() == paper);
        QVERIFY(!s.window->isWindowModified());
        for (int i = 0; i < 5; ++i) {
            undo->redo();
        }
        QCOMPARE(s.floor().size(), std::size_t{3});
        undo->undo();
        QVERIFY(s.floor()[3] != resized && !core::patchBreach(s.doc()->arena(), s.floor()[3]));
    }

    void rectanglesTurnAndPolygonsTakeVertices() {
        Studio s;
        // A rectangle drawn corner to corner, resized by a corner and turned by its knob.
        QTest::mouseClick(s.w().addRectangle, Qt::LeftButton);
        drag(s.view(), {0.1, -0.6}, {0.5, -0.3}, 6);
        QCOMPARE(s.floor().size(), std::size_t{4});
        sim::FloorPatch r = s.floor()[3];
        QVERIFY(r.isRectangle());
        QVERIFY(std::abs(r.size().x - 0.4) < 0.005 && std::abs(r.size().y - 0.3) < 0.005);
        const sim::Vec2 fixed = r.vertices()[0];
        drag(s.view(), r.vertices()[2], r.vertices()[2] + sim::Vec2{0.1, 0.05}, 6);
        r = s.floor()[3];
        QVERIFY((r.vertices()[0] - fixed).length() < 1e-9); // the opposite corner stays
        QVERIFY(std::abs(r.size().x - 0.5) < 0.005 && std::abs(r.size().y - 0.35) < 0.005);
        const int before = s.steps();
        const sim::Vec2 knob = ui::fromScene(s.scene()->handles()->handles().back().at);
        const sim::Vec2 c = r.centre();
        drag(s.view(), knob, c + sim::Vec2{-0.3, 0.3},
             8); // the knob up-left of the centre: a quarter turn less
        QCOMPARE(s.steps(), before + 1);
        QVERIFY2(std::abs(s.floor()[3].angle() - M_PI / 4.0) < 0.02,
                 qPrintable(QString::number(s.floor()[3].angle())));
        QVERIFY((s.floor()[3].centre() - c).length() < 1e-12);
        // A polygon clicked corner by corner and closed with a double-click; a vertex dragged; a vertex added
        // by a double-click on an edge, one removed by a double-click on it.
        QTest::mouseClick(s.w().addPolygon, Qt::LeftButton);
        const std::vector<sim::Vec2> corners = {{-0.5, 0.2}, {-0.2, 0.2}, {-0.35, 0.5}};
        for (const sim::Vec2& p : corners) {
            click(s.view(), p);
        }
        mouse(s.view(), QEvent::MouseButtonDblClick, corners.back(), Qt::LeftButton);
        QCOMPARE(s.floor().size(), std::size_t{5});
        QCOMPARE(s.floor()[4].vertices().size(), std::size_t{3});
        QCOMPARE(s.floor()[4].grey(), 0.0);
        drag(s.view(), s.floor()[4].vertices()[2], {-0.35, 0.6}, 6);
        QVERIFY((s.floor()[4].vertices()[2] - sim::Vec2{-0.35, 0.6}).length() < 0.004);
        const sim::Vec2 mid = (s.floor()[4].vertices()[0] + s.floor()[4].vertices()[1]) * 0.5;
        click(s.view(), mid);
        mouse(s.view(), QEvent::MouseButtonDblClick, mid, Qt::LeftButton);
        QCOMPARE(s.floor()[4].vertices().size(), std::size_t{4});
        click(s.view(), s.floor()[4].vertices()[1]);
        mouse(s.view(), QEvent::MouseButtonDblClick, s.floor()[4].vertices()[1], Qt::LeftButton);
        QCOMPARE(s.floor()[4].vertices().size(), std::size_t{3});
        // A vertex dragged across the polygon makes no bow tie: it stops short, and says so.
        const std::vector<sim::Vec2> v = s.floor()[4].vertices();
        QTest::mouseClick(s.w().addPolygon, Qt::LeftButton);
        for (const sim::Vec2& p : std::vector<sim::Vec2>{{0.2, 0.1}, {0.5, 0.1}, {0.5, 0.4}, {0.2, 0.4}}) {
            click(s.view(), p);
        }
        QTest::keyClick(s.view(), Qt::Key_Return);
        QCOMPARE(s.floor().size(), std::size_t{6});
        drag(s.view(), {0.2, 0.4}, {0.7, 0.25}, 10);
        QVERIFY(!core::patchBreach(s.doc()->arena(), s.floor()[5]));
        QVERIFY2(s.status().contains(QStringLiteral("patch 6 (polygon 6) crosses itself")),
                 qPrintable(s.status()));
        QVERIFY(s.floor()[4].vertices() == v);
    }

    void wallBlocksAreRecolouredFromATime() {
        Studio s;
        const core::WallEvents before = s.doc()->mission().walls;
        // Block 9 clicked on the ring, block 16 Shift-clicked: the eight blocks of the two left walls.
        click(s.view(), s.blockPoint(8));
        click(s.view(), s.blockPoint(15), Qt::ShiftModifier);
        QCOMPARE(s.scene()->selectedBlocks(), (std::set<int>{8, 9, 10, 11, 12, 13, 14, 15}));
        QVERIFY2(s.w().blocks->text().contains(QStringLiteral("9–16")), qPrintable(s.w().blocks->text()));
        click(s.view(), s.blockPoint(3), Qt::ControlModifier);
        QCOMPARE(s.scene()->selectedBlocks().size(), std::size_t{9});
        click(s.view(), s.blockPoint(3), Qt::ControlModifier);
        // Blue from 40 s.
        choose(s.w().wallColour, s.w().wallColour->findData(static_cast<int>(sim::Colour::Blue)));
        type(s.w().wallFrom, QStringLiteral("40"));
        QCOMPARE(s.editor()->timeline()->time(), 40.0);
        const int steps = s.steps();
        QTest::mouseClick(s.w().paint, Qt::LeftButton);
        QCOMPARE(s.steps(), steps + 1);
        const core::WallEvents& after = s.doc()->mission().walls;
        for (double t : {0.0, 39.9, 40.0, 60.0, 119.9}) {
            const auto was = core::wallColoursAt(before, t, 24), now = core::wallColoursAt(after, t, 24);
            for (int b = 0; b < 24; ++b) {
                QCOMPARE(now[static_cast<std::size_t>(b)], b >= 8 && b <= 15 && t >= 40.0
                                                               ? sim::Colour::Blue
                                                               : was[static_cast<std::size_t>(b)]);
            }
        }
        // The arena is drawn as it is at the timeline's time.
        const std::vector<sim::Colour> drawn = core::wallColoursAt(after, 40.0, 24);
        QCOMPARE(s.scene()->time(), 40.0);
        QCOMPARE(s.scene()->arenaItem()->time(), 40.0);
        QCOMPARE(drawn[8], sim::Colour::Blue);
        s.doc()->undoStack()->undo();
        QVERIFY(s.doc()->mission().walls == before);
        // A rubber band from outside the arena over the top wall selects its four blocks (5 to 8).
        drag(s.view(), {-0.7, 1.05}, {0.7, 0.8}, 6);
        QCOMPARE(s.scene()->selectedBlocks(), (std::set<int>{4, 5, 6, 7}));
        // Nothing selected: refused, and nothing changes.
        click(s.view(), {0.0, 0.0});
        s.scene()->selectBlocks({});
        QVERIFY(!s.w().paint->isEnabled());
        QVERIFY(!s.editor()->arenaPanel()->paintBlocks({}, 10.0, sim::Colour::Red));
        QVERIFY(s.status().contains(QStringLiteral("No wall block selected")));
        QVERIFY(!s.editor()->arenaPanel()->paintBlocks({30}, 10.0, sim::Colour::Red));
        QVERIFY2(s.status().contains(QStringLiteral("block 31")), qPrintable(s.status()));
        QVERIFY(s.doc()->mission().walls == before);
    }

    void theCueIsDraggedOnTheTimeline() {
        Studio s;
        ui::WallTimeline* t = s.editor()->timeline();
        const int steps = s.steps();
        const int y = t->markerY();
        dragWidget(t, QPoint(static_cast<int>(std::lround(t->xOf(60.0))), y),
                   QPoint(static_cast<int>(std::lround(t->xOf(40.0))), y), 8);
        QCOMPARE(s.steps(), steps + 1); // one drag, one step
        const std::vector<double> times = core::wallChangeTimes(s.doc()->mission().walls);
        QCOMPARE(times.size(), std::size_t{2});
        QVERIFY2(std::abs(times[1] - 40.0) < 0.6, qPrintable(QString::number(times[1])));
        // Beyond the end of the run: it stops there, and says why.
        const double cue = times[1];
        dragWidget(t, QPoint(static_cast<int>(std::lround(t->xOf(cue))), y), QPoint(t->width() + 50, y), 4);
        // A change at 120 s would never show in a 120-s run: the last control step is 119.9 s.
        QCOMPARE(core::wallChangeTimes(s.doc()->mission().walls)[1], 119.9);
        QVERIFY2(s.status().contains(
                     QStringLiteral("stops at 119.9 s, the last step before the end of the mission "
                                    "(120 s)")),
                 qPrintable(s.status()));
        // A click on the strip shows the arena at that time.
        QTest::mouseClick(t, Qt::LeftButton, {}, QPoint(static_cast<int>(std::lround(t->xOf(90.0))), 30));
        QVERIFY(std::abs(s.scene()->time() - 90.0) < 0.6);
        s.doc()->undoStack()->undo();
        s.doc()->undoStack()->undo();
        QCOMPARE(core::wallChangeTimes(s.doc()->mission().walls), (std::vector<double>{0.0, 60.0}));
    }

    void aStartDiscIsDrawnAndFixedPosesDragged() {
        Studio s;
        choose(s.w().startKind, 1); // in a disc
        QCOMPARE(s.scene()->tool(), ui::ArenaScene::Tool::DrawDisc);
        drag(s.view(), {-0.3, -0.55}, {-0.3, -0.3}, 6);
        const sim::StartDistribution& start = s.doc()->mission().start;
        QVERIFY(start.region().has_value());
        QVERIFY((start.region()->centre() - sim::Vec2{-0.3, -0.55}).length() < 0.005);
        QVERIFY(std::abs(start.region()->radius() - 0.25) < 0.005);
        QVERIFY(s.scene()->startItem()->start() == start); // drawn faintly
        QVERIFY(s.scene()->startItem()->isVisible());
        // Too small a disc for 20 robots: refused, the start as it was.
        choose(s.w().startKind, 0);
        QVERIFY(!s.doc()->mission().start.region());
        s.doc()->undoStack()->undo();
        QVERIFY(s.doc()->mission().start.region().has_value());
        QVERIFY(!s.editor()->arenaPanel()->setStartRegion(
            sim::FloorPatch::disc({}, {0.0, 0.0}, 0.12, sim::FloorPatch::kWhite)));
        QVERIFY2(s.status().contains(QStringLiteral("Start region refused: it cannot hold the 20 robots")),
                 qPrintable(s.status()));
        // The start region resized by its handle: too small is refused along the way.
        s.w().editStart->click();
        QVERIFY(s.scene()->startRegionSelected());
        const sim::FloorPatch region = *s.doc()->mission().start.region();
        drag(s.view(), region.centre() + sim::Vec2{region.radius(), 0.0},
             region.centre() + sim::Vec2{0.05, 0.0}, 6);
        QVERIFY(s.doc()->mission().start.region()->radius() > 0.1);
        QVERIFY2(s.status().contains(QStringLiteral("start region cannot hold the 20 robots")),
                 qPrintable(s.status()));
        // Fixed poses: 20 robots, pose 1 dragged as a robot is, one step.
        choose(s.w().startKind, 3);
        QVERIFY(s.doc()->mission().start.isFixed());
        const std::vector<sim::Pose> poses = s.doc()->mission().start.poses();
        const int steps = s.steps();
        drag(s.view(), poses[0].position, {0.5, 0.5}, 8);
        QCOMPARE(s.steps(), steps + 1);
        QVERIFY((s.doc()->mission().start.poses()[0].position - sim::Vec2{0.5, 0.5}).length() < 0.004);
        QVERIFY(!core::startBreach(s.doc()->arena(), s.doc()->mission().start));
    }

    void savedReopenedAndTheSame() {
        Studio s;
        QTest::mouseClick(s.w().addRectangle, Qt::LeftButton);
        drag(s.view(), {0.1, -0.6}, {0.5, -0.3}, 6);
        choose(s.w().startKind, 1);
        drag(s.view(), {-0.3, -0.55}, {-0.3, -0.3}, 6);
        s.editor()->arenaPanel()->moveWallChange(60.0, 40.0);
        const nlohmann::json edited = core::MissionFile::toJson(s.doc()->mission());
        QVERIFY(edited["version"] == "1.1"); // a rectangle
        const QString out = s.dir.filePath(QStringLiteral("edited.json"));
        QVERIFY(s.window->saveAs(out));
        QVERIFY(!s.window->isWindowModified());
        QVERIFY(withoutGenerator(core::MissionFile::toJson(core::MissionFile::load(out.toStdString()))) ==
                withoutGenerator(edited));
        QVERIFY(s.window->openFile(out));
        QVERIFY(withoutGenerator(core::MissionFile::toJson(s.doc()->mission())) == withoutGenerator(edited));
        // Without the rectangle the file is version 1.0, as every older file.
        s.editor()->arenaPanel()->deletePatch(3);
        QVERIFY(core::MissionFile::toJson(s.doc()->mission())["version"] == "1.0");
    }

    void featuresAndLabelsFollowThePatches() {
        Studio s(QStringLiteral("CD.json"));
        s.editor()->setCurrent(0, 0);
        ui::FeaturePanel* panel = s.editor()->featurePanel();
        QCOMPARE(panel->features().size(), std::size_t{80});
        QCOMPARE(panel->groupNames(),
                 (QStringList{"white disc", "right triangle", "left triangle", "nearest peer"}));
        QTest::mouseClick(s.w().addDisc, Qt::LeftButton);
        drag(s.view(), {0.2, 0.45}, {0.2, 0.6}, 4);
        QCOMPARE(panel->features().size(), std::size_t{100});
        QCOMPARE(panel->groupNames().value(3), QStringLiteral("disc 4"));
        // Renamed in its name field: the labels follow.
        type(s.w().patchName, QStringLiteral("top disc"));
        QCOMPARE(s.floor()[3].name(), std::string("top disc"));
        QCOMPARE(panel->groupNames().value(3), QStringLiteral("top disc"));
        // Moved up the list: its features come before the left triangle's.
        const std::vector<double> phi = panel->features();
        QTest::mouseClick(s.w().up, Qt::LeftButton);
        QCOMPARE(panel->groupNames().value(2), QStringLiteral("top disc"));
        QVERIFY(std::equal(phi.begin() + 60, phi.begin() + 80, panel->features().begin() + 40));
        // Every demonstration's features follow: the same as the core computes for the new floor.
        QVERIFY(panel->features() ==
                core::demonstrationFeatures(s.doc()->mission(),
                                            s.doc()->mission().subMissions[0].demonstrations[0]));
        // Coloured.
        choose(s.w().patchColour, 4); // black
        QCOMPARE(s.floor()[2].grey(), 0.0);
        type(s.w().patchGrey, QStringLiteral("0.35"));
        QCOMPARE(s.floor()[2].grey(), 0.35);
        QVERIFY(s.w().patches->item(2)->text().contains(QStringLiteral("grey 0.35")));
    }

    void subMissionsAreEditedAndBadOnesRefused() {
        Studio s;
        QCOMPARE(s.w().subMissionCount->value(), 2);
        type(s.w().label[1], QStringLiteral("A"));
        QVERIFY2(
            s.status().contains(QStringLiteral("sub-mission 2 (A): label \"A\" is the label of an earlier "
                                               "sub-mission")),
            qPrintable(s.status()));
        QCOMPARE(s.doc()->mission().subMissions[1].label, std::string("B"));
        QCOMPARE(s.w().label[1]->text(), QStringLiteral("B"));
        type(s.w().label[1], QStringLiteral("Q"));
        QCOMPARE(s.doc()->mission().subMissions[1].label, std::string("Q"));
        type(s.w().end[0], QStringLiteral("130"));
        QVERIFY2(s.status().contains(
                     QStringLiteral("sub-mission 1 (A): end is after the end of the mission (120 s)")),
                 qPrintable(s.status()));
        QCOMPARE(s.w().end[0]->value(), 60.0);
        type(s.w().end[0], QStringLiteral("45"));
        QCOMPARE(s.doc()->mission().subMissions[0].end, 45.0);
        type(s.w().end[1], QStringLiteral("100"));
        QCOMPARE(s.doc()->mission().duration, 100.0); // the mission lasts until its last sub-mission ends
        // One sub-mission: the second goes with its demonstrations; undo brings them back.
        s.w().subMissionCount->setFocus();
        QTest::keyClick(s.w().subMissionCount, Qt::Key_Down);
        QCOMPARE(s.doc()->subMissionCount(), 1);
        QCOMPARE(s.doc()->mission().duration, 45.0);
        s.doc()->undoStack()->undo();
        QCOMPARE(s.doc()->subMissionCount(), 2);
        QCOMPARE(s.doc()->demonstrationCount(1), 5);
        type(s.w().missionName, QStringLiteral("AQ"));
        QCOMPARE(s.doc()->mission().name, std::string("AQ"));
    }

    void newMissionsFromScratchAndFromAnyTwoFiles() {
        Studio s;
        auto* blank = s.window->findChild<QAction*>(QStringLiteral("newMissionAction"));
        QVERIFY(blank != nullptr);
        blank->trigger();
        QVERIFY(s.doc()->mission().floor.empty());
        QCOMPARE(s.doc()->subMissionCount(), 2);
        // Its one demonstration (the grid at the centre) on an empty floor: the 20 nearest-peer values only.
        QCOMPARE(s.editor()->featurePanel()->features().size(), std::size_t{20});
        QCOMPARE(s.editor()->featurePanel()->groupNames(), QStringList{QStringLiteral("nearest peer")});
        s.editor()->arenaPanel()->addPatch(sim::FloorPatch::disc("spot", {0.0, 0.0}, 0.3, 1.0));
        QCOMPARE(s.editor()->featurePanel()->features().size(), std::size_t{40});
        QVERIFY(s.window->isWindowModified());
        // Sub-mission B of AB then C of CD: any mission file, either of its sub-missions.
        QVERIFY(s.window->newFromPair(kMissions + QStringLiteral("/AB.json"),
                                      kMissions + QStringLiteral("/CD.json"), 1, 0));
        QCOMPARE(s.doc()->mission().name, std::string("BC"));
        const core::Mission bc =
            core::MissionFile::load((kMissions + QStringLiteral("/BC.json")).toStdString());
        QVERIFY(core::MissionFile::toJson(s.doc()->mission()).at("subMissions") ==
                core::MissionFile::toJson(bc).at("subMissions"));
        // The examples are listed apart from the paper's missions.
        QCOMPARE(s.window->browser()->paths(QStringLiteral("examples")).size(), 1);
        QCOMPARE(s.window->browser()->paths(QStringLiteral("composite")).size(), 15);
    }

    void arenaEditsReachTheRecoveryFile() {
        Studio s;
        QTest::mouseClick(s.w().addDisc, Qt::LeftButton);
        drag(s.view(), {0.3, -0.35}, {0.3, -0.15}, 4);
        QTRY_VERIFY_WITH_TIMEOUT(s.window->recoveryFile().exists(), 3000);
        const auto pending = ui::RecoveryFile::pending();
        QCOMPARE(pending.size(), std::size_t{1});
        QCOMPARE(pending[0].mission.floor.size(), std::size_t{4});
        QVERIFY(pending[0].mission.floor[3] == s.floor()[3]);
    }

    void theManualBaselineNeedsMachinesForItsLabels() {
        Studio s;
        s.window->newMission();
        ui::DesignSettingsForm* form = s.window->runPanel()->settingsForm();
        const std::string problem = core::manualBaselineProblem(s.doc()->mission(), "");
        QVERIFY2(problem.find("no manual baseline for sub-missions 1, 2") != std::string::npos,
                 problem.c_str());
        QCOMPARE(form->unavailable(core::DesignMethod::Manual), QString::fromStdString(problem));
        // The same words as dtf design refuses it with.
        QTemporaryDir runs;
        core::DesignSettings manual;
        manual.method = core::DesignMethod::Manual;
        try {
            core::DemonstrationDesign::create(runs.filePath(QStringLiteral("x")).toStdString(), manual,
                                              s.doc()->mission());
            QFAIL("accepted");
        } catch (const core::DesignSettingsError& e) {
            QCOMPARE(std::string(e.what()), problem);
        }
        s.window->runPanel()->setRunsRoot(runs.path());
        s.window->runPanel()->setSettings(manual);
        QVERIFY(s.window->runPanel()->start().isEmpty());
        QCOMPARE(s.window->runPanel()->message(), QString::fromStdString(problem));
        // Labels that have machines: available again.
        s.editor()->arenaPanel()->setSubMission(0, QStringLiteral("A"), QString(), 60.0);
        s.editor()->arenaPanel()->setSubMission(1, QStringLiteral("B"), QString(), 120.0);
        QVERIFY(form->unavailable(core::DesignMethod::Manual).isEmpty());
    }

    void theExampleMissionIsMadeByTheEditorAlone() {
        QTemporaryDir dir;
        const QString made = dir.filePath(QStringLiteral("WG.json"));
        QProcess tool;
        tool.start(QStringLiteral(DTF_MAKE_EXAMPLE_MISSION), {made});
        QVERIFY(tool.waitForFinished(60000));
        QVERIFY2(tool.exitCode() == 0, tool.readAllStandardError().constData());
        const QString committed = kMissions + QStringLiteral("/examples/WG.json");
        const core::Mission m = core::MissionFile::load(committed.toStdString());
        QVERIFY(withoutGenerator(core::MissionFile::toJson(core::MissionFile::load(made.toStdString()))) ==
                withoutGenerator(core::MissionFile::toJson(m)));
        // Four patches, the cue at 40 s on a subset of the walls, a start disc.
        QCOMPARE(m.floor.size(), std::size_t{4});
        QCOMPARE(core::wallChangeTimes(m.walls), (std::vector<double>{0.0, 40.0}));
        const auto at40 = core::wallColoursAt(m.walls, 40.0, 24);
        QCOMPARE(std::count(at40.begin(), at40.end(), sim::Colour::Blue), 8);
        QVERIFY(m.start.region() && m.start.region()->kind() == sim::FloorPatch::Kind::Disc);
        QProcess check;
        check.start(QStringLiteral(DTF_EXECUTABLE),
                    {QStringLiteral("mission"), QStringLiteral("check"), committed});
        QVERIFY(check.waitForFinished(30000));
        QVERIFY2(check.exitCode() == 0, check.readAllStandardError().constData());
        QVERIFY(check.readAllStandardOutput().contains("a valid mission WG"));
    }

    void designsOfEachRacingMethodFinishOnTheExample() {
        Studio s(QStringLiteral("examples/WG.json"));
        ui::RunPanel* panel = s.window->runPanel();
        QTemporaryDir runs;
        panel->setRunsRoot(runs.path());
        panel->setThreads(2);
        s.window->showTab(1);
        QVERIFY(!panel->settingsForm()->unavailable(core::DesignMethod::Manual).isEmpty());
        QSignalSpy finished(panel, &ui::RunPanel::runFinished);
        // As a user does it: the method from the list, the smoke preset, Start design.
        QPushButton* smoke = nullptr;
        QPushButton* startButton = nullptr;
        for (QPushButton* b : panel->findChildren<QPushButton*>()) {
            smoke = b->text() == QStringLiteral("smoke") ? b : smoke;
            startButton = b->text() == QStringLiteral("Start design") ? b : startButton;
        }
        QVERIFY(smoke != nullptr && startButton != nullptr);
        QComboBox* methods = panel->settingsForm()->methodBox();
        QStringList folders;
        for (core::DesignMethod method :
             {core::DesignMethod::Mo, core::DesignMethod::TwoSo, core::DesignMethod::TwoSoSeq}) {
            choose(methods, methods->findData(static_cast<int>(method)));
            QCOMPARE(panel->settings().method, method);
            QTest::mouseClick(smoke, Qt::LeftButton);
            QVERIFY(panel->settings().budget == core::DesignBudget::smoke());
            QTest::mouseClick(startButton, Qt::LeftButton);
            QVERIFY2(panel->message().startsWith(QStringLiteral("Queued")), qPrintable(panel->message()));
        }
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 3, 540000);
        for (int i = 0; i < 3; ++i) {
            QVERIFY2(finished[i][1].toBool(), qPrintable(panel->message()));
            folders << finished[i][0].toString();
            QCOMPARE(core::RunFolder(folders[i].toStdString()).settings().method,
                     (std::array{core::DesignMethod::Mo, core::DesignMethod::TwoSo,
                                 core::DesignMethod::TwoSoSeq})[i]);
            QCOMPARE(panel->runList()->state(folders[i]), QStringLiteral("finished"));
            const core::RunFolder run(folders[i].toStdString());
            QVERIFY(run.mission().name == "WG");
            QVERIFY(std::isfinite(run.result().score.l2));
        }
        // The replay shows where the robots start, faintly, in the first second only.
        QVERIFY(s.window->openRunResult(folders[2], 1));
        ui::ReplayView* replay = s.window->replayView();
        replay->setFrame(0);
        QVERIFY(replay->startShown());
        replay->setFrame(replay->frameAtStep(20));
        QVERIFY(!replay->startShown());
    }
};

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("dtf-studio"));
    QApplication::setApplicationName(QStringLiteral("DTF Studio arena tests"));
    QStandardPaths::setTestModeEnabled(true);
    TestArenaEditor test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_arenaeditor.moc"
