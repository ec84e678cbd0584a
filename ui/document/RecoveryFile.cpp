// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/document/RecoveryFile.h"

#include "core/mission/MissionFile.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <csignal>
#include <stdexcept>

namespace dtf::ui {

namespace {
/// Whether this program runs now with that process id (its recovery file is then not offered). Process ids
/// come round again: a live process of another program with the id does not count.
bool running(qint64 pid) {
    if (pid <= 0 || pid == QCoreApplication::applicationPid() || ::kill(static_cast<pid_t>(pid), 0) != 0) {
        return false;
    }
    const QString exe = QFile::symLinkTarget(QStringLiteral("/proc/%1/exe").arg(pid));
    return exe.isEmpty() || exe == QFile::symLinkTarget(QStringLiteral("/proc/self/exe"));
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
            const nlohmann::json j = nlohmann::json::parse(file.readAll().toStdString());
            if (j.value("format", "") != "dtf-recovery") {
                throw std::runtime_error("is not a dtf-recovery file");
            }
            if (running(j.value("pid", qint64{0}))) {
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
    return out;
}

} // namespace dtf::ui
