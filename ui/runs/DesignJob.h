// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DemonstrationDesign.h"
#include "core/experiment/ResultsTable.h"
#include "ui/runs/BackgroundJob.h"

#include <QString>

#include <atomic>

Q_DECLARE_METATYPE(dtf::core::DesignProgress)
Q_DECLARE_METATYPE(dtf::core::IterationRecord)

namespace dtf::ui {

/// One design run off the GUI thread: core::DemonstrationDesign in its run folder on a thread of its
/// own. The core's callbacks come back as queued signals (progress at most 20 times a second, so the event
/// loop never floods), and cancel() asks the core's stop token to stop at the next race step; what is done
/// stays in the folder and resume() continues it.
class DesignJob : public BackgroundJob {
    Q_OBJECT
public:
    /// A new run in `folder` (created; it must not exist or be empty).
    DesignJob(QString folder, core::DesignSettings settings, core::Mission mission, int threads,
              QObject* parent = nullptr);
    /// Continues the run in `folder`.
    DesignJob(QString folder, int threads, QObject* parent = nullptr);
    ~DesignJob() override; ///< stops the run and waits for it

    QString folder() const { return folder_; }
    QString label() const { return label_; }
    /// Whether it continues a run that was there before it (rather than beginning one).
    bool isResume() const { return resume_; }
    /// Writes a new run's folder (its mission and settings) without designing, so that a job that never
    /// started can be resumed later (the program closing with it queued); true when the folder holds its
    /// run. A resume's folder is there already.
    bool writeFolder() const;

signals:
    void progressed(const dtf::core::DesignProgress& p);
    void iterationDone(const dtf::core::IterationRecord& it);
    // finished(completed, message): completed when result.json is written; otherwise stopped (resumable)
    // or failed with `message`.

private:
    void work(std::stop_token stop) override;

    QString folder_;
    QString label_;
    bool resume_ = false;
    core::DesignSettings settings_;
    core::Mission mission_;
    int threads_ = 0;
    std::atomic<long long> lastProgressMs_{0};
};

} // namespace dtf::ui
