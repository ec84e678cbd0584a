// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DesignSettings.h"

#include <QWidget>

#include <functional>

class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;

namespace dtf::ui {

class ConvergencePlot;
class DesignJob;
class DesignQueue;
class DesignSettingsForm;
class MissionDocument;
class RunList;

/// Designs from the open mission: the method and its budgets (DesignSettingsForm), a queue of runs executed
/// one after the other off the GUI thread (DesignQueue of DesignJob), a progress bar with the iteration, race
/// step, experiments used of the budget, elapsed and remaining time, cancel (what is done stays, resumable),
/// the live convergence plot, and the list of the runs in the runs folder with the result of the one
/// selected.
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

    /// Queues a design of the document's mission with the panel's settings; returns its folder, or an empty
    /// string (with the reason shown) when the settings do not fit the mission or the start is cancelled.
    /// With unsaved edits it asks first (setUnsavedEditsPrompt): the run records the mission it runs, and
    /// names its file only when the file holds that mission.
    QString start();
    /// Queues the continuation of a stopped run.
    bool resume(const QString& folder);
    /// Stops the running design at its next race step; queued ones stay queued.
    void cancel();
    bool isBusy() const;
    /// Drops the queue and stops the running design (closing the window).
    void stopAll();
    /// Shows a run's iterations and result.
    void openRun(const QString& folder);

    RunList* runList() const { return list_; }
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
    void statusMessage(const QString& text, int timeoutMs = 0);

private:
    void watch(DesignJob* job);
    void jobFinished(const QString& folder, const QString& label, bool completed, const QString& message);
    void refreshList();
    void showMessage(const QString& text, bool error);
    /// Which methods can design for the document's mission (the manual baseline needs a machine per label).
    void updateMethods();

    MissionDocument* document_ = nullptr;
    std::function<UnsavedEdits()> askUnsaved_;
    std::function<bool()> save_;
    DesignSettingsForm* form_;
    DesignQueue* queue_;
    QPushButton *startButton_, *cancelButton_, *resumeButton_;
    QProgressBar* progress_;
    QLabel* progressLabel_;
    QLabel* message_;
    ConvergencePlot* convergence_;
    RunList* list_;
    QPlainTextEdit* result_;
    QLabel* rootLabel_;
};

} // namespace dtf::ui
