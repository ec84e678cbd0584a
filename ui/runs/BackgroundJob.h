// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMetaObject>
#include <QObject>
#include <QString>

#include <stop_token>
#include <thread>
#include <utility>

namespace dtf::ui {

/// Work off the GUI thread that reports through the event loop (DesignJob, EvaluationJob). It owns its
/// thread, which runs below the GUI thread's priority so that the window gets the CPU the moment it needs
/// it on a machine whose every core simulates; cancel() asks it to stop through its stop token; what the
/// thread tells the GUI is posted to this object's thread.
class BackgroundJob : public QObject {
    Q_OBJECT
public:
    bool isRunning() const { return running_; }
    void start(); ///< once; a second call while it runs does nothing
    void cancel();

signals:
    /// completed: the work's result is there; otherwise cancelled, stopped or failed with `message`.
    void finished(bool completed, const QString& message);

protected:
    explicit BackgroundJob(QObject* parent) : QObject(parent) {}
    /// Derived destructors call it first, since the thread uses their members.
    void stopAndWait();
    /// The work, on the job's thread.
    virtual void work(std::stop_token stop) = 0;

    /// Runs `f` on this object's thread, through its event loop.
    template <typename F>
    void post(F f) {
        QMetaObject::invokeMethod(this, std::move(f), Qt::QueuedConnection);
    }
    /// From the job's thread: on this object's thread, `keep` runs (to store a result), then the job
    /// ends and says so.
    template <typename F>
    void finish(bool completed, QString message, F keep) {
        post([this, completed, message = std::move(message), keep = std::move(keep)]() mutable {
            keep();
            running_ = false;
            emit finished(completed, message);
        });
    }
    void finish(bool completed, QString message) {
        finish(completed, std::move(message), [] {});
    }

private:
    bool running_ = false;
    std::jthread thread_;
};

} // namespace dtf::ui
