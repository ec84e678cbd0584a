// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/document/RecoveryFile.h"

#include "base/JsonFile.h"
#include "core/mission/MissionFile.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <fcntl.h>
#include <stdexcept>
#include <sys/file.h>
#include <unistd.h>

namespace dtf::ui {

namespace {
QString lockPath(const QString& folder, qint64 pid) {
    return folder + QStringLiteral("/session-%1.lock").arg(pid);
}

/// Each running program holds an flock on its session-<pid>.lock for as long as it lives. The system drops
/// the lock when the process ends in any way, before it is reaped: a zombie, or a pid now used by another
/// program, holds nothing. (The pid alone cannot tell: kill(pid, 0) succeeds on a zombie, whose /proc
/// entry cannot be read.)
void holdSessionLock(const QString& folder) {
    static const int fd = [&folder] {
        const QByteArray path = QFile::encodeName(lockPath(folder, QCoreApplication::applicationPid()));
        const int f = ::open(path.constData(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (f >= 0 && ::flock(f, LOCK_EX | LOCK_NB) != 0) {
            ::close(f);
            return -1;
        }
        return f; // kept open until the process ends
    }();
    (void)fd;
}

/// Whether the program that wrote a recovery file still runs (its file is then not offered). This
/// program's own file counts as left behind: a later start in the same process offers it.
bool running(const QString& folder, qint64 pid) {
    if (pid <= 0 || pid == QCoreApplication::applicationPid()) {
        return false;
    }
    const QByteArray path = QFile::encodeName(lockPath(folder, pid));
    const int f = ::open(path.constData(), O_RDWR | O_CLOEXEC);
    if (f < 0) {
        return false; // no lock: its program has gone (every program takes its lock before writing)
    }
    const bool held = ::flock(f, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    ::close(f);
    return held;
}
} // namespace

QString RecoveryFile::folder() {
    const QString dir =
        QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
    QDir().mkpath(dir);
    return dir;
}

RecoveryFile::RecoveryFile()
    : path_(folder() + QStringLiteral("/session-%1.json").arg(QCoreApplication::applicationPid())) {
    holdSessionLock(folder());
}

void RecoveryFile::write(const core::Mission& mission, const QString& originalPath) const {
    const nlohmann::json j = {
        {"format", "dtf-recovery"},
        {"version", "1.0"},
        {"pid", QCoreApplication::applicationPid()},
        {"savedAt", QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString()},
        {"originalPath", originalPath.toStdString()},
        {"mission", core::MissionFile::toJson(mission)}};
    const std::string text = j.dump(1);
    QSaveFile f(path_);
    if (!f.open(QIODevice::WriteOnly) ||
        f.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size()) ||
        !f.commit()) {
        throw std::runtime_error("cannot write the recovery file " + path_.toStdString() + ": " +
                                 f.errorString().toStdString());
    }
}

void RecoveryFile::remove() const {
    QFile::remove(path_);
}

bool RecoveryFile::exists() const {
    return QFile::exists(path_);
}

std::vector<RecoveryFile::Pending> RecoveryFile::pending(QStringList* unreadable) {
    std::vector<Pending> out;
    const QDir dir(folder());
    for (const QFileInfo& f :
         dir.entryInfoList({QStringLiteral("session-*.json")}, QDir::Files, QDir::Time)) {
        try {
            QFile file(f.absoluteFilePath());
            if (!file.open(QIODevice::ReadOnly)) {
                throw std::runtime_error("cannot be read");
            }
            const nlohmann::json j = base::parseJson(file.readAll().toStdString(), "the file");
            if (j.value("format", "") != "dtf-recovery") {
                throw std::runtime_error("is not a dtf-recovery file");
            }
            if (running(dir.absolutePath(), j.value("pid", qint64{0}))) {
                continue; // another DTF Studio has this document open
            }
            Pending p;
            p.path = f.absoluteFilePath();
            p.originalPath = QString::fromStdString(j.value("originalPath", ""));
            p.savedAt = QString::fromStdString(j.value("savedAt", ""));
            p.mission = core::MissionFile::fromJson(j.at("mission"),
                                                    f.absoluteFilePath().toStdString() + " (mission)");
            out.push_back(std::move(p));
        } catch (const std::exception& e) {
            if (unreadable != nullptr) {
                *unreadable << f.absoluteFilePath() + QStringLiteral(": ") + QString::fromUtf8(e.what());
            }
        }
    }
    // Lock files of programs gone whose recovery file is gone too (saved, discarded, restored) are litter.
    for (const QFileInfo& f : dir.entryInfoList({QStringLiteral("session-*.lock")}, QDir::Files)) {
        const qint64 pid = f.completeBaseName().mid(8).toLongLong();
        if (pid != QCoreApplication::applicationPid() && !running(dir.absolutePath(), pid) &&
            !QFile::exists(dir.absoluteFilePath(QStringLiteral("session-%1.json").arg(pid)))) {
            QFile::remove(f.absoluteFilePath());
        }
    }
    return out;
}

} // namespace dtf::ui
