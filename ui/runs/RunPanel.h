// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DesignSettings.h"
#include "ui/runs/DurationEstimate.h"
#include "ui/runs/SittingPace.h"

#include <QWidget>

#include <functional>

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTabWidget;

namespace dtf::ui {

class ConvergencePlot;
class DesignJob;
class DesignQueue;
class DesignSettingsForm;
class EvaluationPanel;
class MissionDocument;
class RunList;

/// Designs from the open mission: the method and its budgets (DesignSettingsForm, as last used), the time
/// a design is expected to take here, a queue of runs executed one after the other off the GUI thread
/// (DesignQueue of DesignJob), a progress bar with the iteration, race step, experiments used of the
/// budget, elapsed and remaining time (at this sitting's pace), cancel (what is done stays, resumable), the
/// convergence plot, and the list of the runs in the runs folder (filtered, sorted, deleted, two compared).
///
/// One run is current (clicked or reached with the keyboard): the summary, the convergence plot, Replay,
/// Controller and Evaluate all show it. The running design's convergence is drawn live while it is the
/// current run.
///
/// What the window wires: setUnsavedEditsPrompt, setLongRunPrompt, setDeletePrompt (the questions),
/// compareRequested (to a compare view), and at start-up interruptedRuns() with resumeInterrupted() or
/// forgetInterrupted() after asking.
class RunPanel : public QWidget {
    Q_OBJECT
public:
    explicit RunPanel(QWidget* parent = nullptr);
    ~RunPanel() override;

    void setDocument(MissionDocument* document);
    void setRunsRoot(const QString& folder);
    QString runsRoot() const;

    core::DesignSettings settings() const;
    void setSettings(const core::DesignSettings& s);
    void setThreads(int threads);

    /// What to do when a design starts while the mission has unsaved edits.
    enum class UnsavedEdits {
        Save,      ///< save the mission first, then run it: the run names its file
        RunEdited, ///< run the mission as it is in the editor: the run names no file
        Cancel,
    };
    /// How the panel asks about unsaved edits, and how it saves the document (false: not saved). Without
    /// them, the edited version runs.
    void setUnsavedEditsPrompt(std::function<UnsavedEdits()> ask, std::function<bool()> save) {
        askUnsaved_ = std::move(ask);
        save_ = std::move(save);
    }

    /// The question before a design that is expected to take over an hour (DurationEstimate): `text` says
    /// how long and why; false does not start it. Without it, the design starts.
    void setLongRunPrompt(std::function<bool(const QString& text)> ask) { askLong_ = std::move(ask); }
    /// Deleting runs moves their folders to the trash (`trash`, QFile::moveToTrash unless replaced: false
    /// where the platform has none); the folders that cannot go there are deleted for good only when
    /// `confirm` (given those folders) says yes. Without `confirm` they stay.
    void setDeletePrompt(std::function<bool(const QStringList& folders)> confirm) {
        confirmDelete_ = std::move(confirm);
    }
    void setTrash(std::function<bool(const QString& folder)> trash) { trash_ = std::move(trash); }
    /// The clock of the time-left estimate, in seconds (a steady clock unless replaced).
    void setClock(std::function<double()> seconds) { clock_ = std::move(seconds); }

    /// Queues a design of the document's mission with the panel's settings; returns its folder, or an empty
    /// string (with the reason shown) when the settings do not fit the mission or the start is cancelled.
    /// With unsaved edits it asks first (setUnsavedEditsPrompt), and before a design expected to take over
    /// an hour (setLongRunPrompt): the run records the mission it runs, and names its file only when the
    /// file holds that mission. The settings are remembered for the next start of the program.
    QString start();
    /// Queues the continuation of a stopped run.
    bool resume(const QString& folder);
    /// Stops the running design at its next race step; queued ones stay queued.
    void cancel();
    bool isBusy() const;
    /// Drops the queue and stops the running design (closing the window); remembers both, written so that
    /// they can be resumed (interruptedRuns), and the form's settings.
    void stopAll();
    /// The runs that were running or queued when the panel last stopped (stopAll, in this or an earlier
    /// start of the program) and can still be resumed.
    QStringList interruptedRuns() const;
    /// Queues the continuation of every interrupted run and forgets them; returns how many were queued.
    int resumeInterrupted();
    void forgetInterrupted();
    /// Shows a run's iterations and result (and makes it current when listed).
    void openRun(const QString& folder);
    /// Deletes runs (setDeletePrompt), never one running, queued or in use elsewhere; returns how many went.
    int deleteRuns(const QStringList& folders);
    /// Emits compareRequested for the two runs selected; false unless exactly two are.
    bool compareSelected();
    /// "expected ≈ 1 h 05 min (from 6 recent DTF-MO designs here)", or "no estimate yet": what is shown
    /// beside Start for the settings shown.
    QString expectedDuration() const;
    /// The seconds left of the running design at this sitting's pace, when known.
    std::optional<double> secondsLeft() const { return pace_.secondsLeft(); }

    RunList* runList() const { return list_; }
    EvaluationPanel* evaluation() const { return evaluation_; }
    /// The current run's summary and evaluation, one tab each.
    QTabWidget* details() const { return details_; }
    QPushButton* compareButton() const { return compareButton_; }
    QPushButton* deleteButton() const { return deleteButton_; }
    QPushButton* evaluateButton() const { return evaluateButton_; }
    QComboBox* missionFilter() const { return missionFilter_; }
    QComboBox* methodFilter() const { return methodFilter_; }
    QComboBox* stateFilter() const { return stateFilter_; }
    QLineEdit* textFilter() const { return textFilter_; }
    DesignSettingsForm* settingsForm() const { return form_; }
    ConvergencePlot* convergence() const { return convergence_; }
    QProgressBar* progressBar() const { return progress_; }
    QString progressText() const;
    QString resultText() const;
    QString message() const;

signals:
    void runFinished(const QString& folder, bool completed);
    /// The user asked to replay a finished run, or to see its controller.
    void replayRequested(const QString& folder);
    void controllerRequested(const QString& folder);
    /// The user asked to compare the two runs selected.
    void compareRequested(const QString& folderA, const QString& folderB);
    void statusMessage(const QString& text, int timeoutMs = 0);

private:
    void watch(DesignJob* job);
    void jobFinished(const QString& folder, const QString& label, bool completed, const QString& message);
    void refreshList();
    void showMessage(const QString& text, bool error);
    /// Which methods can design for the document's mission (the manual baseline needs a machine per label).
    void updateMethods();
    /// The current run changed: the summary, the plot, the evaluation and the buttons follow it.
    void currentChanged();
    void updateButtons();
    void updateFilters();
    void applyFilter();
    void updateExpected();
    void remember() const;
    /// The finished runs' timing, for the expected duration.
    std::vector<DurationEstimate::Measured> measured() const;

    MissionDocument* document_ = nullptr;
    std::function<UnsavedEdits()> askUnsaved_;
    std::function<bool()> save_;
    std::function<bool(const QString&)> askLong_;
    std::function<bool(const QStringList&)> confirmDelete_;
    std::function<bool(const QString&)> trash_;
    std::function<double()> clock_;
    SittingPace pace_;
    QString shown_; ///< the run the summary and the plot show
    DesignSettingsForm* form_;
    DesignQueue* queue_;
    QPushButton *startButton_, *cancelButton_, *resumeButton_;
    QPushButton *replayButton_, *controllerButton_, *evaluateButton_, *compareButton_, *deleteButton_;
    QLabel* expected_;
    QComboBox *missionFilter_, *methodFilter_, *stateFilter_;
    QLineEdit* textFilter_;
    QTabWidget* details_;
    EvaluationPanel* evaluation_;
    QProgressBar* progress_;
    QLabel* progressLabel_;
    QLabel* message_;
    ConvergencePlot* convergence_;
    RunList* list_;
    QPlainTextEdit* result_;
    QLabel* rootLabel_;
};

} // namespace dtf::ui
