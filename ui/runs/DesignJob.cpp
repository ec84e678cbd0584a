// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/DesignJob.h"

#include "core/design/RunFolder.h"

#include <QFileInfo>

#include <chrono>

namespace dtf::ui {

namespace {
void registerTypes() {
    qRegisterMetaType<core::DesignProgress>();
    qRegisterMetaType<core::IterationRecord>();
}

long long nowMs() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}
} // namespace

DesignJob::DesignJob(QString folder, core::DesignSettings settings, core::Mission mission, int threads,
                     QObject* parent)
    : BackgroundJob(parent), folder_(std::move(folder)), settings_(std::move(settings)),
      mission_(std::move(mission)), threads_(threads) {
    registerTypes();
    label_ = QStringLiteral("%1 %2 seed %3")
                 .arg(QString::fromUtf8(core::methodLabel(settings_.method).data()),
                      QString::fromStdString(mission_.name))
                 .arg(settings_.seed);
}

DesignJob::DesignJob(QString folder, int threads, QObject* parent)
    : BackgroundJob(parent), folder_(std::move(folder)), resume_(true), threads_(threads) {
    registerTypes();
    label_ = QStringLiteral("resume %1").arg(QFileInfo(folder_).fileName());
}

DesignJob::~DesignJob() {
    stopAndWait();
}

bool DesignJob::writeFolder() const {
    if (resume_ || isRunning()) {
        return core::RunFolder::holdsRun(folder_.toStdString());
    }
    try {
        (void)core::RunFolder::create(folder_.toStdString(), settings_, mission_);
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

void DesignJob::work(std::stop_token stop) {
    try {
        core::DemonstrationDesign run =
            resume_ ? core::DemonstrationDesign::open(folder_.toStdString())
                    : core::DemonstrationDesign::create(folder_.toStdString(), settings_, mission_);
        run.setThreads(threads_);
        run.setStopToken(stop);
        run.onProgress([this](const core::DesignProgress& p) {
            const long long now = nowMs();
            if (now - lastProgressMs_.load() < 50 && p.used < p.budget) {
                return;
            }
            lastProgressMs_ = now;
            post([this, p] { emit progressed(p); });
        });
        run.onIteration([this](int loop, const core::LearningIteration& it) {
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
        finish(completed, message);
    } catch (const std::exception& e) {
        finish(false, QString::fromUtf8(e.what()));
    }
}

} // namespace dtf::ui
