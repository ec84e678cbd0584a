// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DesignSettings.h"

#include <QObject>
#include <QStringList>

#include <deque>
#include <memory>

namespace dtf::ui {

class DesignJob;

/// The design runs of this program, executed one after the other: the one running and those queued behind
/// it. It owns the jobs and names their folders; the run panel shows what it reports.
class DesignQueue : public QObject {
    Q_OBJECT
public:
    explicit DesignQueue(QObject* parent = nullptr);
    ~DesignQueue() override; ///< drops the queue, stops the running job and waits for it

    /// `<root>/<mission>/<method>-seed<seed>`, then -2, -3 ... while that folder is taken (on disk and not
    /// empty, or by a job here). The mission's name is free text: made safe as a folder name.
    QString freeFolder(const QString& root, const std::string& missionName, core::DesignMethod method,
                       std::uint64_t seed) const;

    /// Queues a job and starts it when nothing runs.
    void add(std::unique_ptr<DesignJob> job);
    /// Asks the running job to stop at its next race step; false when nothing runs.
    bool cancel();
    /// Drops the queued jobs and stops the running one. Returns the folders of both, the queued new runs'
    /// written (DesignJob::writeFolder) so that all of them can be resumed later.
    QStringList stopAll();

    bool isBusy() const { return running_ != nullptr || !queue_.empty(); }
    const DesignJob* running() const { return running_.get(); }
    QStringList runningFolders() const;
    QStringList queuedFolders() const;

signals:
    /// A job left the queue and runs; connect to its progress signals here.
    void started(dtf::ui::DesignJob* job);
    /// The running job ended (completed: result.json written); the next one starts after this returns.
    void finished(const QString& folder, const QString& label, bool completed, const QString& message);
    /// The queue or the running job changed.
    void changed();

private:
    void startNext();
    bool taken(const QString& folder) const;

    std::unique_ptr<DesignJob> running_;
    std::deque<std::unique_ptr<DesignJob>> queue_;
};

} // namespace dtf::ui
