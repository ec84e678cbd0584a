// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/DesignJob.h"

#include "core/design/RunFolder.h"

#include <QFileInfo>
#include <QMetaObject>

#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace dtf::ui {

namespace {
long long nowMs() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}
} // namespace

DesignJob::DesignJob(QString folder, core::DesignSettings settings, core::Mission mission, int threads,
                     QObject* parent)
    : QObject(parent), folder_(std::move(folder)), settings_(std::move(settings)),
      mission_(std::move(mission)), threads_(threads) {
    label_ = QStringLiteral("%1 %2 seed %3")
                 .arg(QString::fromUtf8(core::methodLabel(settings_.method).data()),
                      QString::fromStdString(mission_.name))
                 .arg(settings_.seed);
}

DesignJob::DesignJob(QString folder, int threads, QObject* parent)
    : QObject(parent), folder_(std::move(folder)), resume_(true), threads_(threads) {
    label_ = QStringLiteral("resume %1").arg(QFileInfo(folder_).fileName());
}

DesignJob::~DesignJob() {
    cancel();
    if (thread_.joinable()) {
        thread_.join();
    }
}

bool DesignJob::writeFolder() const {
    if (resume_ || running_) {
        return core::RunFolder::holdsRun(folder_.toStdString());
    }
    try {
        (void)core::RunFolder::create(folder_.toStdString(), settings_, mission_);
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

void DesignJob::start() {
    if (running_) {
        return;
    }
    qRegisterMetaType<core::DesignProgress>();
    qRegisterMetaType<core::IterationRecord>();
    running_ = true;
    thread_ = std::jthread([this](std::stop_token stop) { work(std::move(stop)); });
}

void DesignJob::cancel() {
    thread_.request_stop();
}

void DesignJob::work(std::stop_token stop) {
#ifdef __linux__
    // Below the GUI thread: on a machine whose every core simulates, the window still gets the CPU the
    // moment it needs it. Linux keeps a nice value per thread, and the simulation threads this one starts
    // inherit it.
    ::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 10);
#endif
    // Everything the worker tells the GUI goes through the event loop of this object's thread.
    const auto post = [this](auto f) { QMetaObject::invokeMethod(this, std::move(f), Qt::QueuedConnection); };
    try {
        core::DemonstrationDesign run =
            resume_ ? core::DemonstrationDesign::open(folder_.toStdString())
                    : core::DemonstrationDesign::create(folder_.toStdString(), settings_, mission_);
        run.setThreads(threads_);
        run.setStopToken(stop);
        run.onProgress([this, post](const core::DesignProgress& p) {
            const long long now = nowMs();
            if (now - lastProgressMs_.load() < 50 && p.used < p.budget) {
                return;
            }
            lastProgressMs_ = now;
            post([this, p] { emit progressed(p); });
        });
        run.onIteration([post, this](int loop, const core::LearningIteration& it) {
            core::IterationRecord r;
            r.loop = loop;
            r.iteration = it.iteration;
            r.weights = it.weights;
            r.margins = it.margins;
            r.distances = it.distances;
            r.l2 = it.l2;
            post([this, r] { emit iterationDone(r); });
        });
        const std::optional<core::DesignResult> result = run.run();
        const bool completed = result.has_value();
        const QString message = completed
                                    ? QStringLiteral("L2 %1 on fresh seeds").arg(result->score.l2, 0, 'f', 3)
                                    : QStringLiteral("stopped; resumable");
        post([this, completed, message] {
            running_ = false;
            emit finished(completed, message);
        });
    } catch (const std::exception& e) {
        const QString message = QString::fromUtf8(e.what());
        post([this, message] {
            running_ = false;
            emit finished(false, message);
        });
    }
}

} // namespace dtf::ui
