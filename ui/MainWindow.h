// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/document/RecoveryFile.h"

#include <QMainWindow>
#include <QMessageBox>
#include <QTimer>

#include <functional>
#include <memory>

class QTabWidget;
class QUndoGroup;
class QUndoView;

class QToolBar;

namespace dtf::ui {

class DemonstrationEditor;
class CompareView;
class ControllerView;
class FigureBrowser;
class ReplayView;
class MissionBrowser;
class MissionDocument;
class RunPanel;
class UserGuide;

/// The desktop program's window: the mission browser, the demonstration editor and the undo history around
/// one open mission document; files (new from a pair, open, save, save as, recent, drag and drop), the
/// recovery file, and the remembered layout and session.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(const QString& missionsFolder, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a mission file; on failure shows the loader's message and keeps the document as it was.
    bool openFile(const QString& path);
    bool save();
    bool saveAs(const QString& path);
    /// Starts a composite mission from sub-mission `firstSub` of one mission file and `secondSub` of another
    /// (a file of one sub-mission: 0), unsaved until saved.
    bool newFromPair(const QString& firstPath, const QString& secondPath, int firstSub = 0,
                     int secondSub = 0);
    /// Starts a mission of one's own from core::Mission::blank (unsaved until saved).
    bool newMission();
    /// Offers the recovery files left by a crash or kill; returns whether one was restored.
    bool offerRecovery();
    /// Reopens the mission of the last session, when there is one and it still reads.
    bool restoreLastSession();
    /// Offers to resume the designs that were running or queued when the program last closed: Yes queues
    /// them again, No forgets them (their folders stay resumable from the run list), Cancel asks again at
    /// the next start. Returns how many were queued.
    int offerInterruptedRuns();

    MissionDocument* document() const { return document_.get(); }
    DemonstrationEditor* editor() const { return editor_; }
    MissionBrowser* browser() const { return browser_; }
    RunPanel* runPanel() const { return runs_; }
    FigureBrowser* figureBrowser() const { return figures_; }
    ReplayView* replayView() const { return replay_; }
    ControllerView* controllerView() const { return controller_; }
    CompareView* compareView() const { return compare_; }
    /// Loads a finished run's mission and controller into the replay (simulated on `seed`) and the controller
    /// view; false, with the reason told, when the folder does not hold them.
    bool openRunResult(const QString& folder, std::uint64_t seed = 1);
    /// Opens two finished runs side by side in the Compare tab; false, with the reason told, when either
    /// cannot be read.
    bool compareRuns(const QString& folderA, const QString& folderB);
    /// Shows the tab: 0 demonstrations, 1 runs, 2 replay, 3 controller, 4 figures, 5 compare.
    void showTab(int index);
    const RecoveryFile& recoveryFile() const { return recovery_; }
    /// Help > User guide: the README's walk-through, built into the program; opened at the desktop
    /// program's section, and raised when already open.
    UserGuide* showUserGuide();

    /// How the window asks and tells (message boxes by default; tests answer them without a dialog).
    using Ask = std::function<QMessageBox::StandardButton(const QString& title, const QString& text,
                                                          QMessageBox::StandardButtons buttons)>;
    using Tell = std::function<void(const QString& title, const QString& text)>;
    void setPrompts(Ask ask, Tell tell);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void setDocument(std::unique_ptr<MissionDocument> document);
    /// Asks to save unsaved changes; false when the user cancels.
    bool maybeSave();
    void updateTitle();
    void updateEditing();
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void writeRecovery();
    /// View > Zoom in, Zoom out and Fit act on the tab shown: the arena of the editor, the state diagram.
    void zoomShown(double factor);
    /// Shrinks and moves the window into its screen's available area: a layout saved on a larger screen
    /// would otherwise open with its edges and title bar out of reach.
    void fitOnScreen();

    QString missionsFolder_;
    std::unique_ptr<MissionDocument> document_;
    DemonstrationEditor* editor_ = nullptr;
    RunPanel* runs_ = nullptr;
    FigureBrowser* figures_ = nullptr;
    ReplayView* replay_ = nullptr;
    ControllerView* controller_ = nullptr;
    CompareView* compare_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    MissionBrowser* browser_ = nullptr;
    QUndoGroup* undoGroup_ = nullptr;
    QToolBar* editTools_ = nullptr;
    QUndoView* history_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QAction* wallsAfter_ = nullptr;
    UserGuide* guide_ = nullptr;
    QTimer autosave_;
    RecoveryFile recovery_;
    Ask ask_;
    Tell tell_;
};

} // namespace dtf::ui
