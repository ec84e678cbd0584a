// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The window's layout on a 1280 x 800 screen (the offscreen platform is given one, see tests/CMakeLists.txt):
// nothing moves between tabs or as the undo step's name grows, the docks keep their size, a layout saved on
// a larger screen opens inside this one, the mission list reads whole, and Help > User guide opens the
// walk-through with its screenshots, from the program's own resources.

#include "ui/MainWindow.h"
#include "ui/arena/ArenaItem.h"
#include "ui/controller/ControllerView.h"
#include "ui/controller/DiagramView.h"
#include "ui/document/MissionDocument.h"
#include "ui/document/StudioSettings.h"
#include "ui/editor/ArenaScene.h"
#include "ui/editor/ArenaView.h"
#include "ui/editor/DemonstrationEditor.h"
#include "ui/editor/MissionBrowser.h"
#include "ui/help/UserGuide.h"
#include "ui/runs/RunPanel.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QMouseEvent>
#include <QScreen>
#include <QSettings>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextFragment>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoStack>

#include <memory>

using namespace dtf;
using dtf::ui::MainWindow;

namespace {

const QString kMissions = QStringLiteral(DTF_MISSIONS_DIR);

/// The window at its default size on the 1280 x 800 screen, on a copy of AB, prompts answered.
struct Studio {
    QTemporaryDir dir;
    std::unique_ptr<MainWindow> window;

    explicit Studio(const QString& runs = QStringLiteral("runs")) {
        const QString file = dir.filePath(QStringLiteral("AB.json"));
        QFile::copy(kMissions + QStringLiteral("/AB.json"), file);
        QFile::setPermissions(file, QFile::ReadOwner | QFile::WriteOwner);
        ui::settings::runsFolder.set(dir.filePath(runs));
        window = std::make_unique<MainWindow>(kMissions);
        window->setPrompts(
            [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Discard; },
            [](const QString&, const QString&) {});
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        QVERIFY(window->openFile(file));
        QApplication::processEvents();
    }
    QTabWidget* tabs() const { return window->findChild<QTabWidget*>(); }
    QDockWidget* dock(const char* name) const { return window->findChild<QDockWidget*>(QLatin1String(name)); }
    QToolBar* tools() const { return window->findChild<QToolBar*>(QStringLiteral("editToolBar")); }
};

/// Where each of the toolbar's buttons is, left to right.
QList<int> buttonPositions(QToolBar* bar) {
    QList<int> out;
    for (QAction* a : bar->actions()) {
        if (QWidget* w = bar->widgetForAction(a)) {
            out << w->x();
        }
    }
    return out;
}

} // namespace

class TestWindowLayout : public QObject {
    Q_OBJECT

private slots:
    void init() { QSettings().clear(); }

    void theScreenIsALaptops() {
        QCOMPARE(QGuiApplication::primaryScreen()->geometry().size(), QSize(1280, 800));
        QCOMPARE(QGuiApplication::primaryScreen()->availableGeometry().size(), QSize(1280, 800));
    }

    void theWindowFitsTheScreen() {
        Studio s;
        const QRect room = s.window->screen()->availableGeometry();
        QVERIFY2(room.contains(s.window->frameGeometry()),
                 qPrintable(QStringLiteral("frame %1x%2 at %3,%4")
                                .arg(s.window->frameGeometry().width())
                                .arg(s.window->frameGeometry().height())
                                .arg(s.window->frameGeometry().x())
                                .arg(s.window->frameGeometry().y())));
    }

    void aLayoutSavedOnALargerScreenOpensInsideThisOne() {
        {
            Studio s;
            s.window->resize(1600, 1000);
            s.window->move(300, 200);
            QVERIFY(s.window->close());
        }
        MainWindow next(kMissions);
        next.show();
        QVERIFY(QTest::qWaitForWindowExposed(&next));
        const QRect room = next.screen()->availableGeometry();
        QVERIFY2(room.contains(next.frameGeometry()), qPrintable(QStringLiteral("frame %1x%2 at %3,%4")
                                                                     .arg(next.frameGeometry().width())
                                                                     .arg(next.frameGeometry().height())
                                                                     .arg(next.frameGeometry().x())
                                                                     .arg(next.frameGeometry().y())));
    }

    void theTabsContentStaysPutFromTabToTab() {
        Studio s;
        const QRect first = s.tabs()->geometry();
        for (int i = 1; i < s.tabs()->count(); ++i) {
            s.window->showTab(i);
            QApplication::processEvents();
            QCOMPARE(s.tabs()->geometry(), first);
        }
        s.window->showTab(0);
        QApplication::processEvents();
        QCOMPARE(s.tabs()->geometry(), first);
    }

    void theDocksKeepTheirWidthFromTabToTab() {
        // The runs folder on a lab's shared disk: a long path above the run list.
        Studio s(QStringLiteral("shared/swarm-robotics-lab/designs-from-demonstrations/study-2026-12/runs"));
        QDockWidget* missions = s.dock("missionsDock");
        QDockWidget* history = s.dock("historyDock");
        const int m = missions->width(), h = history->width();
        QVERIFY2(m >= 240, qPrintable(QString::number(m)));
        for (int i = 1; i < s.tabs()->count(); ++i) {
            s.window->showTab(i);
            QApplication::processEvents();
            QCOMPARE(missions->width(), m);
            QCOMPARE(history->width(), h);
        }
        s.window->showTab(0);
        QApplication::processEvents();
        QCOMPARE(missions->width(), m);
        QCOMPARE(history->width(), h);
    }

    void theMissionListReadsWhole() {
        Studio s;
        auto* list = s.window->browser();
        const int column = list->header()->sectionSize(1);
        int rows = 0;
        for (int g = 0; g < list->topLevelItemCount(); ++g) {
            for (int i = 0; i < list->topLevelItem(g)->childCount(); ++i) {
                QTreeWidgetItem* item = list->topLevelItem(g)->child(i);
                const QString text = item->text(1);
                // Room for every line of the text, wrapped at the column's width.
                const QRect needed =
                    list->fontMetrics().boundingRect(QRect(0, 0, column - 8, 100000), Qt::TextWordWrap, text);
                QVERIFY2(list->visualItemRect(item).height() >= needed.height() ||
                             list->visualItemRect(item).isEmpty(),
                         qPrintable(QStringLiteral("%1: %2 px of %3")
                                        .arg(text)
                                        .arg(list->visualItemRect(item).height())
                                        .arg(needed.height())));
                QVERIFY2(needed.width() <= column, qPrintable(text));
                rows += !list->visualItemRect(item).isEmpty();
            }
        }
        QVERIFY(rows >= 5);
    }

    void theEditToolbarStaysButActsOnlyOnTheEditor() {
        Studio s;
        QVERIFY(s.tools()->isVisible() && s.tools()->isEnabled());
        s.window->showTab(1);
        QApplication::processEvents();
        QVERIFY(s.tools()->isVisible());
        QVERIFY(!s.tools()->isEnabled());
        s.window->showTab(0);
        QApplication::processEvents();
        QVERIFY(s.tools()->isEnabled());
    }

    void toolbarButtonsStayPutAsTheUndoStepIsNamed() {
        Studio s;
        const QList<int> before = buttonPositions(s.tools());
        // A step with a long name: a drag of a robot, then its undo gives the redo a name as well.
        ui::ArenaView* view = s.window->editor()->view();
        view->fitToWindow();
        const sim::Vec2 from = s.window->document()->robots(0, 0)[0];
        const QPoint a = view->mapFromScene(ui::toScene(from));
        const QPoint b = view->mapFromScene(ui::toScene(from + sim::Vec2{0.0, 0.1}));
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, a);
        QMouseEvent move(QEvent::MouseMove, QPointF(b), view->viewport()->mapToGlobal(QPointF(b)),
                         Qt::NoButton, Qt::LeftButton, {});
        QApplication::sendEvent(view->viewport(), &move);
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, b);
        QCOMPARE(s.window->document()->undoStack()->count(), 1);
        QVERIFY(!s.window->document()->undoStack()->undoText().isEmpty());
        QApplication::processEvents();
        QCOMPARE(buttonPositions(s.tools()), before);
        s.window->document()->undoStack()->undo();
        QApplication::processEvents();
        QCOMPARE(buttonPositions(s.tools()), before);
        // The step is named where it does not move anything: the tooltip.
        QAction* redo = s.window->findChild<QAction*>(QStringLiteral("toolRedoAction"));
        QVERIFY(redo != nullptr && redo->isEnabled());
        QVERIFY2(redo->toolTip().size() > 6, qPrintable(redo->toolTip()));
    }

    void viewZoomActsOnTheTabShown() {
        Studio s;
        const QString run =
            kMissions + QStringLiteral("/../bench/results/twelve-missions/runs/EA/2so/design-1");
        QVERIFY(s.window->openRunResult(run));
        s.window->showTab(3);
        QApplication::processEvents();
        ui::DiagramView* diagram = s.window->controllerView()->diagramView();
        const double fitted = diagram->zoom();
        const QTransform arena = s.window->editor()->view()->transform();
        s.tabs()->tabBar()->setFocus(); // the window's shortcuts, not the diagram's own keys
        QTest::keySequence(s.window.get(), QKeySequence::ZoomIn);
        QVERIFY2(diagram->zoom() > 1.2 * fitted, qPrintable(QString::number(diagram->zoom() / fitted)));
        QCOMPARE(s.window->editor()->view()->transform(), arena);
        QTest::keySequence(s.window.get(), QKeySequence(Qt::CTRL | Qt::Key_0));
        QVERIFY(diagram->fitted());
        QVERIFY(std::abs(diagram->zoom() - fitted) < 1e-9);
        // On the editor's tab the same keys zoom the arena.
        s.window->showTab(0);
        s.tabs()->tabBar()->setFocus();
        QTest::keySequence(s.window.get(), QKeySequence::ZoomIn);
        QVERIFY(s.window->editor()->view()->transform().m11() > 1.2 * arena.m11());
    }

    void userGuideOpensTheWalkThroughWithItsPictures() {
        Studio s;
        QAction* open = s.window->findChild<QAction*>(QStringLiteral("userGuideAction"));
        QVERIFY(open != nullptr);
        open->trigger();
        auto* guide = s.window->findChild<ui::UserGuide*>();
        QVERIFY(guide != nullptr && guide->isVisible());
        const QStringList sections = guide->sections();
        QVERIFY(sections.contains(QStringLiteral("Quick start")));
        QVERIFY(std::any_of(sections.begin(), sections.end(),
                            [](const QString& h) { return h.startsWith(ui::UserGuide::startSection()); }));
        // Opened at the desktop program's walk-through: its heading is at the top of the page.
        QTextBrowser* text = guide->browser();
        const QTextCursor top = text->cursorForPosition(QPoint(4, 4));
        QVERIFY2(top.block().text().startsWith(ui::UserGuide::startSection()) ||
                     top.block().previous().text().startsWith(ui::UserGuide::startSection()),
                 qPrintable(top.block().text()));
        // Every screenshot the guide shows is in the program, and none is wider than the page.
        int pictures = 0;
        for (QTextBlock b = text->document()->begin(); b.isValid(); b = b.next()) {
            for (auto it = b.begin(); !it.atEnd(); ++it) {
                if (it.fragment().charFormat().isImageFormat()) {
                    const QTextImageFormat f = it.fragment().charFormat().toImageFormat();
                    QVERIFY2(QFile::exists(QStringLiteral(":/guide/") + f.name()), qPrintable(f.name()));
                    QVERIFY(f.width() <= text->viewport()->width());
                    ++pictures;
                }
            }
        }
        QVERIFY(pictures >= 10);
        // Asked again, the same guide comes back.
        open->trigger();
        QCOMPARE(s.window->findChildren<ui::UserGuide*>().size(), 1);
    }
};

QTEST_MAIN(TestWindowLayout)
#include "tst_windowlayout.moc"
