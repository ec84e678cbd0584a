// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/DesignQueue.h"

#include "ui/runs/DesignJob.h"

#include <QDir>
#include <QRegularExpression>

namespace dtf::ui {

DesignQueue::DesignQueue(QObject* parent) : QObject(parent) {
}

DesignQueue::~DesignQueue() {
    queue_.clear();
    running_.reset(); // stops and joins
}

QString DesignQueue::freeFolder(const QString& root, const std::string& missionName,
                                core::DesignMethod method, std::uint64_t seed) const {
    QString mission = QString::fromStdString(missionName);
    mission.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_.-]")), QStringLiteral("_"));
    if (mission.isEmpty() || mission.startsWith('.')) {
        mission.prepend(QStringLiteral("mission"));
    }
    const QString base =
        QDir(root).filePath(QStringLiteral("%1/%2-seed%3")
                                .arg(mission, QString::fromUtf8(core::methodKey(method).data()))
                                .arg(seed));
    QString folder = base;
    for (int n = 2; taken(folder); ++n) {
        folder = base + QStringLiteral("-%1").arg(n);
    }
    return folder;
}

bool DesignQueue::taken(const QString& folder) const {
    if (QDir(folder).exists() && !QDir(folder).isEmpty()) {
        return true;
    }
    return runningFolders().contains(folder) || queuedFolders().contains(folder);
}

void DesignQueue::add(std::unique_ptr<DesignJob> job) {
    queue_.push_back(std::move(job));
    startNext();
    emit changed();
}

bool DesignQueue::cancel() {
    if (!running_) {
        return false;
    }
    running_->cancel();
    return true;
}

QStringList DesignQueue::stopAll() {
    QStringList stopped = runningFolders();
    for (const auto& job : queue_) {
        if (job->writeFolder()) {
            stopped << job->folder();
        }
    }
    queue_.clear();
    cancel();
    emit changed();
    return stopped;
}

QStringList DesignQueue::runningFolders() const {
    return running_ ? QStringList{running_->folder()} : QStringList{};
}

QStringList DesignQueue::queuedFolders() const {
    QStringList folders;
    for (const auto& j : queue_) {
        folders << j->folder();
    }
    return folders;
}

void DesignQueue::startNext() {
    if (running_ || queue_.empty()) {
        return;
    }
    running_ = std::move(queue_.front());
    queue_.pop_front();
    DesignJob* job = running_.get();
    connect(job, &DesignJob::finished, this, [this](bool completed, const QString& message) {
        const QString folder = running_->folder();
        const QString label = running_->label();
        // Deleted once this slot returns: the job's thread has ended (it posted this as its last act).
        running_.release()->deleteLater();
        emit finished(folder, label, completed, message);
        startNext();
        emit changed();
    });
    emit started(job);
    job->start();
}

} // namespace dtf::ui
