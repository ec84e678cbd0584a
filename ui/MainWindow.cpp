// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/MainWindow.h"

#include "core/control/ControllerFile.h"
#include "core/design/RunFolder.h"
#include "core/mission/MissionFile.h"
#include "ui/compare/CompareView.h"
#include "ui/controller/ControllerView.h"
#include "ui/controller/DiagramView.h"
#include "ui/document/FileDialogs.h"
#include "ui/document/MissionDocument.h"
#include "ui/document/StudioSettings.h"
#include "ui/editor/ArenaScene.h"
#include "ui/editor/ArenaView.h"
#include "ui/editor/DemonstrationEditor.h"
#include "ui/editor/MissionBrowser.h"
#include "ui/editor/NewMissionDialog.h"
#include "ui/editor/ShortcutsDialog.h"
#include "ui/help/UserGuide.h"
#include "ui/plots/FigureBrowser.h"
#include "ui/replay/ReplayView.h"
#include "ui/runs/RunList.h"
#include "ui/runs/RunPanel.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMenuBar>
#include <QMimeData>
#include <QScreen>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>
#include <QUndoGroup>
#include <QUndoView>

#include <algorithm>

namespace dtf::ui {

MainWindow::MainWindow(const QString& missionsFolder, QWidget* parent)
    : QMainWindow(parent), missionsFolder_(missionsFolder), editor_(new DemonstrationEditor),
      runs_(new RunPanel), figures_(new FigureBrowser), replay_(new ReplayView),
      controller_(new ControllerView), compare_(new CompareView), tabs_(new QTabWidget),
      browser_(new MissionBrowser), undoGroup_(new QUndoGroup(this)), history_(new QUndoView(undoGroup_)) {
    setObjectName(QStringLiteral("mainWindow"));
    tabs_->addTab(editor_, tr("Demonstrations"));
    tabs_->addTab(runs_, tr("Runs"));
    tabs_->addTab(replay_, tr("Replay"));
    tabs_->addTab(controller_, tr("Controller"));
    tabs_->addTab(figures_, tr("Figures"));
    tabs_->addTab(compare_, tr("Compare"));
    connect(runs_, &RunPanel::replayRequested, this, [this](const QString& f) {
        if (openRunResult(f)) {
            showTab(2);
        }
    });
    connect(runs_, &RunPanel::controllerRequested, this, [this](const QString& f) {
        if (openRunResult(f)) {
            showTab(3);
        }
    });
    connect(replay_, &ReplayView::statusMessage, this,
            [this](const QString& t, int ms) { statusBar()->showMessage(t, ms); });
    connect(compare_, &CompareView::statusMessage, this,
            [this](const QString& t, int ms) { statusBar()->showMessage(t, ms); });
    tabs_->setDocumentMode(true);
    // A fixed floor for the tabs: left to their pages' own, the first visit of a tab with a wider minimum
    // (a long runs folder path, say) would squeeze the docks, and they would stay narrow.
    tabs_->setMinimumSize(640, 480);
    setCentralWidget(tabs_);
    // Editing acts only where the demonstration is shown: off the editor's tab its actions, the undo
    // history and the edit toolbar are out of reach.
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int) { updateEditing(); });
    runs_->runList()->setBundledMissions(missionsFolder_);
    figures_->setBundledMissions(missionsFolder_);
    runs_->setUnsavedEditsPrompt(
        [this] {
            const auto answer = ask_(
                tr("Unsaved edits"),
                tr("%1 has unsaved edits. Save them first, so that the run names the file it ran? Or run "
                   "the edited version as it is (the run keeps it in its folder, and names no file)?")
                    .arg(document_ ? document_->displayName() : QString()),
                QMessageBox::Save | QMessageBox::Ignore | QMessageBox::Cancel);
            return answer == QMessageBox::Save     ? RunPanel::UnsavedEdits::Save
                   : answer == QMessageBox::Ignore ? RunPanel::UnsavedEdits::RunEdited
                                                   : RunPanel::UnsavedEdits::Cancel;
        },
        [this] { return save(); });
    runs_->setRunsRoot(settings::runsFolder.get().isEmpty()
                           ? QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                                 QStringLiteral("/runs")
                           : settings::runsFolder.get());
    connect(runs_, &RunPanel::statusMessage, this,
            [this](const QString& t, int ms) { statusBar()->showMessage(t, ms); });
    connect(runs_, &RunPanel::compareRequested, this,
            [this](const QString& a, const QString& b) { compareRuns(a, b); });
    runs_->setLongRunPrompt([this](const QString& text) {
        return ask_(tr("A long design"), text + tr("\n\nStart it?"), QMessageBox::Yes | QMessageBox::No) ==
               QMessageBox::Yes;
    });
    runs_->setDeletePrompt([this](const QStringList& folders) {
        return ask_(tr("Delete for good?"),
                    tr("These run folders cannot be moved to the trash here:\n\n%1\n\nDelete them for good?")
                        .arg(folders.join('\n')),
                    QMessageBox::Yes | QMessageBox::No) == QMessageBox::Yes;
    });
    connect(figures_, &FigureBrowser::statusMessage, this,
            [this](const QString& t, int ms) { statusBar()->showMessage(t, ms); });
    setAcceptDrops(true);
    setPrompts({}, {});

    auto* browserDock = new QDockWidget(tr("Missions"), this);
    browserDock->setObjectName(QStringLiteral("missionsDock"));
    browserDock->setWidget(browser_);
    addDockWidget(Qt::LeftDockWidgetArea, browserDock);
    auto* historyDock = new QDockWidget(tr("History"), this);
    historyDock->setObjectName(QStringLiteral("historyDock"));
    history_->setEmptyLabel(tr("<opened>"));
    historyDock->setWidget(history_);
    addDockWidget(Qt::RightDockWidgetArea, historyDock);
    browser_->setMissionsFolder(missionsFolder_);
    connect(browser_, &MissionBrowser::openRequested, this, [this](const QString& p) { openFile(p); });

    connect(editor_, &DemonstrationEditor::statusMessage, this,
            [this](const QString& t, int ms) { statusBar()->showMessage(t, ms); });
    autosave_.setSingleShot(true);
    connect(&autosave_, &QTimer::timeout, this, [this] { writeRecovery(); });

    createActions();
    QMenu* view = menuBar()->findChild<QMenu*>(QStringLiteral("viewMenu"));
    view->addSeparator();
    view->addAction(browserDock->toggleViewAction());
    view->addAction(historyDock->toggleViewAction());

    statusBar()->showMessage(tr("Open a mission from the list on the left, or drop a mission file here"));
    resize(1280, 820);
    // Wide enough for the mission list's names and what they ask for; a saved layout overrides it. On a
    // laptop's screen the history is a tab beside the missions, so that the arena and the state diagrams
    // get the width.
    if (const QScreen* s = screen(); s != nullptr && s->availableGeometry().width() < 1500) {
        tabifyDockWidget(browserDock, historyDock);
        browserDock->raise();
        resizeDocks({browserDock}, {300}, Qt::Horizontal);
    } else {
        resizeDocks({browserDock, historyDock}, {300, 200}, Qt::Horizontal);
    }
    restoreGeometry(settings::mainWindowGeometry.get());
    restoreState(settings::mainWindowState.get());
    fitOnScreen();
    editor_->actions().showGhosts->setChecked(settings::showOtherSubMission.get());
    editor_->scene()->setGhostsVisible(settings::showOtherSubMission.get());
    updateTitle();
}

MainWindow::~MainWindow() {
    editor_->setDocument(nullptr);
    runs_->setDocument(nullptr);
}

void MainWindow::setPrompts(Ask ask, Tell tell) {
    ask_ = ask ? std::move(ask)
               : Ask([this](const QString& title, const QString& text, QMessageBox::StandardButtons b) {
                     QMessageBox box(QMessageBox::Question, title, text, b, this);
                     // The one question with Ignore is whether to run a mission's unsaved edits.
                     if (QAbstractButton* ignore = box.button(QMessageBox::Ignore)) {
                         ignore->setText(tr("Run the edited version"));
                     }
                     return static_cast<QMessageBox::StandardButton>(box.exec());
                 });
    tell_ = tell ? std::move(tell) : Tell([this](const QString& title, const QString& text) {
        QMessageBox::warning(this, title, text);
    });
}

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* blank = file->addAction(tr("New &mission"), this, [this] { newMission(); });
    blank->setObjectName(QStringLiteral("newMissionAction"));
    blank->setStatusTip(tr("A mission of your own: the paper's hexagon, an empty floor, two sub-missions"));
    file->addAction(tr("&New mission from two sub-missions…"), QKeySequence::New, this, [this] {
        NewMissionDialog dialog(browser_->paths(QStringLiteral("sub-missions")), this);
        if (dialog.exec() == QDialog::Accepted) {
            newFromPair(dialog.firstPath(), dialog.secondPath(), dialog.firstSubMission(),
                        dialog.secondSubMission());
        }
    });
    QAction* openAction = file->addAction(tr("&Open…"), QKeySequence::Open, this, [this] {
        const QString p = FileDialogs::openFile(this, tr("Open mission"), missionsFolder_,
                                                tr("Mission files (*.json);;All files (*)"));
        if (!p.isEmpty()) {
            openFile(p);
        }
    });
    openAction->setObjectName(QStringLiteral("openAction"));
    recentMenu_ = file->addMenu(tr("Open &recent"));
    file->addAction(tr("Open e&xperiment…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), this, [this] {
        const QString d =
            FileDialogs::folder(this, tr("Experiment folder (holds results.json)"), missionsFolder_);
        if (!d.isEmpty() && figures_->openExperiment(d)) {
            showTab(4);
        }
    });
    file->addAction(tr("&Figures of the runs"), this, [this] {
        if (figures_->openExperiment(runs_->runsRoot())) {
            showTab(4);
        }
    });
    rebuildRecentMenu();
    file->addSeparator();
    file->addAction(tr("&Save"), QKeySequence::Save, this, [this] { save(); });
    QAction* saveAsAction = file->addAction(tr("Save &as…"), QKeySequence::SaveAs, this, [this] {
        const QString p =
            FileDialogs::saveFile(this, tr("Save mission as"), missionsFolder_, tr("Mission files (*.json)"),
                                  document_ ? QFileInfo(document_->filePath()).fileName() : QString());
        if (!p.isEmpty()) {
            saveAs(p);
        }
    });
    // Ctrl+Shift+S whatever the platform's theme binds (the offscreen and some desktop themes bind none).
    QList<QKeySequence> saveAsKeys = QKeySequence::keyBindings(QKeySequence::SaveAs);
    if (!saveAsKeys.contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S))) {
        saveAsKeys << QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S);
    }
    saveAsAction->setShortcuts(saveAsKeys);
    saveAsAction->setObjectName(QStringLiteral("saveAsAction"));
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = undoGroup_->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = undoGroup_->createRedoAction(this, tr("&Redo"));
    undo->setObjectName(QStringLiteral("undoAction"));
    redo->setObjectName(QStringLiteral("redoAction"));
    // The platform's redo (Ctrl+Shift+Z here) and Ctrl+Y, which many users reach for.
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    if (!redoKeys.contains(QKeySequence(Qt::CTRL | Qt::Key_Y))) {
        redoKeys << QKeySequence(Qt::CTRL | Qt::Key_Y);
    }
    redo->setShortcuts(redoKeys);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    const DemonstrationEditor::Actions& a = editor_->actions();
    edit->addAction(a.selectAll);
    edit->addSeparator();
    edit->addActions({a.addEmpty, a.addRandom, a.addCopy, a.remove, a.moveUp, a.moveDown});
    edit->addSeparator();
    edit->addActions({a.mirrorLeftRight, a.mirrorUpDown, a.scatterDisc, a.scatterPolygon});

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("viewMenu"));
    view->addAction(tr("&Fit to window"), QKeySequence(Qt::CTRL | Qt::Key_0), this,
                    [this] { zoomShown(0.0); });
    view->addAction(tr("Zoom &in"), QKeySequence::ZoomIn, this, [this] { zoomShown(1.25); });
    view->addAction(tr("Zoom &out"), QKeySequence::ZoomOut, this, [this] { zoomShown(0.8); });
    view->addSeparator();
    view->addAction(tr("&Demonstrations"), QKeySequence(Qt::CTRL | Qt::Key_1), this, [this] { showTab(0); });
    view->addAction(tr("&Runs"), QKeySequence(Qt::CTRL | Qt::Key_2), this, [this] { showTab(1); });
    view->addAction(tr("R&eplay"), QKeySequence(Qt::CTRL | Qt::Key_3), this, [this] { showTab(2); });
    view->addAction(tr("&Controller"), QKeySequence(Qt::CTRL | Qt::Key_4), this, [this] { showTab(3); });
    view->addAction(tr("F&igures"), QKeySequence(Qt::CTRL | Qt::Key_5), this, [this] { showTab(4); });
    view->addAction(tr("Com&pare"), QKeySequence(Qt::CTRL | Qt::Key_6), this, [this] { showTab(5); });
    view->addSeparator();
    view->addAction(a.showGhosts);
    connect(a.showGhosts, &QAction::toggled, this, [](bool on) { settings::showOtherSubMission.set(on); });
    wallsAfter_ = view->addAction(tr("&Walls of the second sub-mission"));
    wallsAfter_->setCheckable(true);
    wallsAfter_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    connect(wallsAfter_, &QAction::toggled, this, [this](bool on) {
        if (editor_->arenaMode()) {
            return; // there the timeline sets the time
        }
        // From the end of the first sub-mission on (60 s in the paper's missions).
        const bool two = document_ && document_->subMissionCount() > 1;
        editor_->scene()->setTime(on ? (two ? document_->mission().subMissions[0].end : 60.0) : 0.0);
    });
    // Showing the second sub-mission's demonstrations shows its walls too.
    connect(editor_, &DemonstrationEditor::currentChanged, this, [this](int sub, int) {
        if (document_ && sub < document_->subMissionCount() && !editor_->arenaMode()) {
            const double from =
                sub == 0 ? 0.0 : document_->mission().subMissions[static_cast<std::size_t>(sub - 1)].end;
            // The walls as they are while this sub-mission runs (its start; 0 s for the first).
            editor_->scene()->setTime(from);
            const QSignalBlocker block(wallsAfter_);
            wallsAfter_->setChecked(from > 0.0);
        }
    });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&User guide"), this, [this] { showUserGuide(); })
        ->setObjectName(QStringLiteral("userGuideAction"));
    help->addAction(tr("&Keyboard and mouse…"), QKeySequence::HelpContents, this, [this] {
        QList<QAction*> all;
        for (QMenu* m : menuBar()->findChildren<QMenu*>()) {
            all += m->actions();
        }
        ShortcutsDialog(all, this).exec();
    });
    help->addAction(tr("&About DTF Studio"), this, [this] {
        QMessageBox::about(this, tr("About DTF Studio"),
                           tr("<b>DTF Studio</b><p>Design robot swarms from demonstrations "
                              "(DemoTuttiFrutti).</p><p>GPL-3.0-or-later.</p>"));
    });

    QToolBar* tools = addToolBar(tr("Edit"));
    editTools_ = tools;
    tools->setObjectName(QStringLiteral("editToolBar"));
    // The toolbar's Undo and Redo keep one-word labels, so that the buttons after them stay where they are
    // while the menu's items grow to name the step ("Undo Move robot 3"); the tooltip names it.
    const auto steady = [this, tools](const QString& label, const QString& name, auto trigger,
                                      auto canChanged, auto textChanged, bool can) {
        QAction* step = tools->addAction(label, undoGroup_, trigger);
        step->setObjectName(name);
        step->setEnabled(can);
        step->setToolTip(label);
        connect(undoGroup_, canChanged, step, &QAction::setEnabled);
        connect(undoGroup_, textChanged, step, [step, label](const QString& text) {
            step->setToolTip(text.isEmpty() ? label : label + QStringLiteral(" ") + text);
        });
        return step;
    };
    steady(tr("Undo"), QStringLiteral("toolUndoAction"), &QUndoGroup::undo, &QUndoGroup::canUndoChanged,
           &QUndoGroup::undoTextChanged, undoGroup_->canUndo());
    steady(tr("Redo"), QStringLiteral("toolRedoAction"), &QUndoGroup::redo, &QUndoGroup::canRedoChanged,
           &QUndoGroup::redoTextChanged, undoGroup_->canRedo());
    tools->addSeparator();
    tools->addActions({a.mirrorLeftRight, a.mirrorUpDown, a.scatterDisc, a.scatterPolygon, a.showGhosts});
}

void MainWindow::setDocument(std::unique_ptr<MissionDocument> document) {
    autosave_.stop();
    recovery_.remove(); // the old document is gone on purpose (saved or discarded)
    editor_->setDocument(nullptr);
    if (document_) {
        undoGroup_->removeStack(document_->undoStack());
    }
    document_ = std::move(document);
    if (document_) {
        undoGroup_->addStack(document_->undoStack());
        connect(document_.get(), &MissionDocument::modifiedChanged, this, [this] { updateTitle(); });
        connect(document_.get(), &MissionDocument::filePathChanged, this, [this] { updateTitle(); });
        connect(document_.get(), &MissionDocument::contentChanged, this,
                [this] { autosave_.start(settings::autosaveDelayMs.get()); });
    }
    editor_->setDocument(document_.get());
    runs_->setDocument(document_.get());
    updateEditing();
    updateTitle();
}

void MainWindow::updateEditing() {
    const bool shown = tabs_->currentWidget() == editor_;
    editor_->setEditingActive(shown);
    undoGroup_->setActiveStack(shown && document_ ? document_->undoStack() : nullptr);
    if (editTools_ != nullptr) {
        // Disabled rather than hidden: a toolbar that comes and goes moves every tab's content up and down.
        editTools_->setEnabled(shown);
    }
}

bool MainWindow::openRunResult(const QString& folder, std::uint64_t seed) {
    try {
        // The run folder holds its mission and its controller: it opens wherever it is.
        const core::RunFolder run(folder.toStdString());
        const core::Mission mission = run.mission();
        const core::ControllerDescription controller = run.result().controller;
        const QString label =
            QStringLiteral("%1 (%2)").arg(QFileInfo(folder).fileName(), QString::fromStdString(mission.name));
        replay_->setRun(mission, controller, label);
        replay_->simulate(seed);
        controller_->setController(controller, label);
        return true;
    } catch (const std::exception& e) {
        tell_(tr("Cannot open the run"), QString::fromUtf8(e.what()));
        return false;
    }
}

UserGuide* MainWindow::showUserGuide() {
    if (guide_ == nullptr) {
        guide_ = new UserGuide(this);
        guide_->setAttribute(Qt::WA_DeleteOnClose, false);
    }
    guide_->show();
    guide_->raise();
    guide_->activateWindow();
    guide_->showSection(UserGuide::startSection());
    return guide_;
}

void MainWindow::fitOnScreen() {
    const QScreen* s = screen();
    if (s == nullptr) {
        return;
    }
    const QRect room = s->availableGeometry();
    // The frame is known only once the window is shown; before that, room for a window manager's borders
    // and title bar is kept free.
    const QSize shownFrame = frameGeometry().size() - size();
    const QSize frame = isVisible() && !shownFrame.isEmpty() ? shownFrame : QSize(16, 48);
    const QSize most = room.size() - frame;
    if (width() > most.width() || height() > most.height()) {
        resize(size().boundedTo(most));
    }
    // The title bar within reach: the frame's top-left kept inside the room.
    const QSize outer = size() + frame;
    const QPoint at(std::clamp(x(), room.left(), std::max(room.left(), room.right() + 1 - outer.width())),
                    std::clamp(y(), room.top(), std::max(room.top(), room.bottom() + 1 - outer.height())));
    if (at != pos()) {
        move(at);
    }
}

bool MainWindow::compareRuns(const QString& folderA, const QString& folderB) {
    if (!compare_->setRuns(folderA, folderB)) {
        tell_(tr("Cannot compare the runs"), compare_->message());
        return false;
    }
    showTab(5);
    return true;
}

void MainWindow::zoomShown(double factor) {
    // 0: fit. The editor's arena, or the state diagram; the other tabs fit their content themselves.
    if (tabs_->currentWidget() == controller_) {
        DiagramView* diagram = controller_->diagramView();
        if (factor > 0.0) {
            diagram->zoomBy(factor);
        } else {
            diagram->fitToView();
        }
    } else if (tabs_->currentWidget() == editor_) {
        if (factor > 0.0) {
            editor_->view()->zoomBy(factor);
        } else {
            editor_->view()->fitToWindow();
        }
    }
}

void MainWindow::showTab(int index) {
    tabs_->setCurrentIndex(index);
}

bool MainWindow::openFile(const QString& path) {
    if (!maybeSave()) {
        return false;
    }
    std::unique_ptr<MissionDocument> doc;
    try {
        doc = MissionDocument::load(path);
    } catch (const std::exception& e) {
        tell_(tr("Cannot open the mission"), QString::fromUtf8(e.what()));
        return false;
    }
    const QString absolute = doc->filePath();
    setDocument(std::move(doc));
    browser_->addOpenedFile(absolute);
    addRecentFile(absolute);
    settings::lastMission.set(absolute);
    statusBar()->showMessage(tr("Opened %1").arg(absolute), 4000);
    return true;
}

bool MainWindow::save() {
    if (!document_) {
        return false;
    }
    if (document_->filePath().isEmpty()) {
        const QString p =
            FileDialogs::saveFile(this, tr("Save mission"), missionsFolder_, tr("Mission files (*.json)"));
        return !p.isEmpty() && saveAs(p);
    }
    return saveAs(document_->filePath());
}

bool MainWindow::saveAs(const QString& path) {
    if (!document_) {
        return false;
    }
    try {
        document_->save(path);
    } catch (const std::exception& e) {
        tell_(tr("Cannot save the mission"),
              QString::fromUtf8(e.what()) + tr("\n\nThe mission is still unsaved."));
        return false;
    }
    autosave_.stop();
    recovery_.remove();
    browser_->addOpenedFile(document_->filePath());
    addRecentFile(document_->filePath());
    settings::lastMission.set(document_->filePath());
    statusBar()->showMessage(tr("Saved %1").arg(document_->filePath()), 4000);
    return true;
}

bool MainWindow::newFromPair(const QString& firstPath, const QString& secondPath, int firstSub,
                             int secondSub) {
    if (!maybeSave()) {
        return false;
    }
    try {
        // One sub-mission of each file: a file of several gives the one asked for, as a mission of its own
        // named by its label.
        const auto single = [](const QString& path, int k) {
            core::Mission m = core::MissionFile::load(path.toStdString());
            if (m.subMissions.size() > 1) {
                const std::string label = m.subMissions.at(static_cast<std::size_t>(k)).label;
                m = m.alone(static_cast<std::size_t>(k));
                m.name = label;
            }
            return m;
        };
        const core::Mission first = single(firstPath, firstSub);
        const core::Mission second = single(secondPath, secondSub);
        auto doc = std::make_unique<MissionDocument>(core::Mission::composite(first, second));
        setDocument(std::move(doc));
        document_->markRestored(); // never saved: unsaved from the start
    } catch (const std::exception& e) {
        tell_(tr("Cannot make the mission"), QString::fromUtf8(e.what()));
        return false;
    }
    return true;
}

bool MainWindow::newMission() {
    if (!maybeSave()) {
        return false;
    }
    setDocument(std::make_unique<MissionDocument>(core::Mission::blank()));
    document_->markRestored(); // never saved: unsaved from the start
    editor_->setArenaMode(true);
    statusBar()->showMessage(
        tr("A new mission: add floor patches, set the walls, the start and the sub-missions "
           "in Arena, then draw the demonstrations"),
        8000);
    return true;
}

bool MainWindow::offerRecovery() {
    QStringList unreadable;
    std::vector<RecoveryFile::Pending> pending = RecoveryFile::pending(&unreadable);
    if (!unreadable.isEmpty()) {
        tell_(tr("Recovery files that cannot be read"), unreadable.join('\n'));
    }
    for (RecoveryFile::Pending& p : pending) {
        const QString what = p.originalPath.isEmpty()
                                 ? tr("an unsaved mission %1").arg(QString::fromStdString(p.mission.name))
                                 : p.originalPath;
        // Stored in UTC; told in the user's own time.
        const QDateTime at = QDateTime::fromString(p.savedAt, Qt::ISODate);
        const QString when =
            at.isValid() ? QLocale().toString(at.toLocalTime(), QLocale::ShortFormat) : p.savedAt;
        const auto answer = ask_(
            tr("Recover unsaved work?"),
            tr("DTF Studio did not close normally. Unsaved changes to %1 were kept at %2.\n\nRestore them? "
               "(No deletes the recovery file; the saved mission file is untouched either way.)")
                .arg(what, when),
            QMessageBox::Yes | QMessageBox::No | QMessageBox::Cancel);
        if (answer == QMessageBox::Cancel) {
            return false;
        }
        if (answer == QMessageBox::No) {
            QFile::remove(p.path);
            continue;
        }
        if (!maybeSave()) {
            return false;
        }
        setDocument(std::make_unique<MissionDocument>(std::move(p.mission), p.originalPath));
        document_->markRestored();
        writeRecovery();                  // ours now: a second crash keeps it
        if (p.path != recovery_.path()) { // a crashed run with the same process id wrote our own name
            QFile::remove(p.path);
        }
        if (!p.originalPath.isEmpty()) {
            browser_->addOpenedFile(p.originalPath);
        }
        statusBar()->showMessage(tr("Restored unsaved changes to %1").arg(what), 6000);
        return true;
    }
    return false;
}

bool MainWindow::restoreLastSession() {
    const QString last = settings::lastMission.get();
    return !last.isEmpty() && QFileInfo::exists(last) && openFile(last);
}

int MainWindow::offerInterruptedRuns() {
    const QStringList runs = runs_->interruptedRuns();
    if (runs.isEmpty()) {
        return 0;
    }
    const auto answer =
        ask_(tr("Resume interrupted designs?"),
             tr("When DTF Studio last closed, %n design(s) were running or queued:\n\n%1\n\nResume them now? "
                "(No forgets this list; each run stays resumable from the run list.)",
                nullptr, static_cast<int>(runs.size()))
                 .arg(runs.join('\n')),
             QMessageBox::Yes | QMessageBox::No | QMessageBox::Cancel);
    if (answer == QMessageBox::No) {
        runs_->forgetInterrupted();
        return 0;
    }
    if (answer != QMessageBox::Yes) {
        return 0;
    }
    const int queued = runs_->resumeInterrupted();
    showTab(1);
    return queued;
}

void MainWindow::writeRecovery() {
    if (!document_ || !document_->isModified()) {
        recovery_.remove(); // back where it was saved: nothing to recover
        return;
    }
    try {
        recovery_.write(document_->mission(), document_->filePath());
    } catch (const std::exception& e) {
        statusBar()->showMessage(QString::fromUtf8(e.what()), 8000);
    }
}

bool MainWindow::maybeSave() {
    if (!document_ || !document_->isModified()) {
        return true;
    }
    const auto answer =
        ask_(tr("Unsaved changes"), tr("%1 has unsaved changes. Save them?").arg(document_->displayName()),
             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save) {
        return save();
    }
    return answer == QMessageBox::Discard;
}

void MainWindow::updateTitle() {
    const QString name = document_ ? document_->displayName() + QStringLiteral("[*]") : QString();
    setWindowTitle(name.isEmpty() ? tr("DTF Studio") : name + QStringLiteral(" — DTF Studio"));
    setWindowModified(document_ && document_->isModified());
}

void MainWindow::addRecentFile(const QString& path) {
    QStringList recent = settings::recentFiles.get();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > 10) {
        recent.removeLast();
    }
    settings::recentFiles.set(recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList recent = settings::recentFiles.get();
    for (const QString& p : recent) {
        recentMenu_->addAction(QFileInfo(p).fileName() + QStringLiteral("  (") + QFileInfo(p).absolutePath() +
                                   ')',
                               this, [this, p] { openFile(p); });
    }
    recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    if (runs_->isBusy() && ask_(tr("A design is running"),
                                tr("Stop the running and queued designs? What is done stays in their run "
                                   "folders and can be resumed."),
                                QMessageBox::Yes | QMessageBox::Cancel) != QMessageBox::Yes) {
        event->ignore();
        return;
    }
    runs_->stopAll(); // at its next race step; the folder stays resumable
    settings::runsFolder.set(runs_->runsRoot());
    settings::mainWindowGeometry.set(saveGeometry());
    settings::mainWindowState.set(saveState());
    autosave_.stop();
    recovery_.remove();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls() && !event->mimeData()->urls().isEmpty() &&
        event->mimeData()->urls().first().isLocalFile()) {
        event->acceptProposedAction();
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QString path = event->mimeData()->urls().first().toLocalFile();
    event->acceptProposedAction();
    // Opened after the drop returns: a dialog inside a drop handler would hold the drag source.
    QTimer::singleShot(0, this, [this, path] { openFile(path); });
}

} // namespace dtf::ui
