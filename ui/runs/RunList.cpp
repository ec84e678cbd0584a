// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/RunList.h"

#include "base/FolderLock.h"
#include "core/design/DemonstrationDesign.h"
#include "core/mission/MissionFile.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <nlohmann/json.hpp>

namespace dtf::ui {

namespace {
constexpr int kFolderRole = Qt::UserRole + 1;
constexpr int kStateRole = Qt::UserRole + 2;

} // namespace

nlohmann::json readRunFile(const QString& folder, const char* name) {
    QFile f(folder + '/' + QLatin1String(name));
    if (!f.open(QIODevice::ReadOnly)) {
        return {};
    }
    return nlohmann::json::parse(f.readAll().toStdString(), nullptr, false);
}

RunList::RunList(QWidget* parent) : QTreeWidget(parent) {
    setHeaderLabels({tr("Run"), tr("Mission"), tr("Method"), tr("Seed"), tr("State")});
    setRootIsDecorated(false);
    setUniformRowHeights(true);
    setSortingEnabled(true);
    sortByColumn(0, Qt::AscendingOrder);
    connect(this, &QTreeWidget::itemActivated, this,
            [this](QTreeWidgetItem* item) { emit runActivated(item->data(0, kFolderRole).toString()); });
}

void RunList::setBundledMissions(const QString& folder) {
    bundled_ = folder;
    bundledText_.clear();
    refresh();
}

bool RunList::isBundled(const nlohmann::json& mission) {
    if (bundled_.isEmpty() || !mission.is_object()) {
        return true; // nothing to compare with: no mark
    }
    try {
        const std::string name = mission.value("name", std::string());
        auto it = bundledText_.find(name);
        if (it == bundledText_.end()) {
            const QString file = bundled_ + '/' + QString::fromStdString(name) + QStringLiteral(".json");
            std::string text;
            if (QFileInfo::exists(file)) {
                text = core::MissionFile::toJson(core::MissionFile::load(file.toStdString())).dump();
            }
            it = bundledText_.emplace(name, text).first;
        }
        // Both as MissionFile writes them, so that layout and number formatting do not count.
        return !it->second.empty() &&
               core::MissionFile::toJson(core::MissionFile::fromJson(mission, "mission.json")).dump() ==
                   it->second;
    } catch (const std::exception&) {
        return false;
    }
}

void RunList::setRoot(const QString& folder) {
    root_ = QDir(folder).absolutePath();
    refresh();
}

void RunList::refresh(const QStringList& running, const QStringList& queued) {
    const QString keep = selectedFolder();
    clear();
    if (root_.isEmpty()) {
        return;
    }
    QStringList folders;
    QDirIterator it(root_, {QStringLiteral("settings.json")}, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        folders << QFileInfo(it.next()).absolutePath();
    }
    for (const QString& q : queued + running) { // a job's folder appears when its thread has made it
        if (!folders.contains(q)) {
            folders << q;
        }
    }
    for (const QString& folder : folders) {
        const nlohmann::json settings = readRunFile(folder, "settings.json");
        const nlohmann::json mission = readRunFile(folder, "mission.json");
        const nlohmann::json result = readRunFile(folder, "result.json");
        QString state, shown, reason;
        if (running.contains(folder)) {
            state = QStringLiteral("running");
            shown = tr("running");
        } else if (queued.contains(folder)) {
            state = QStringLiteral("queued");
            shown = tr("queued");
        } else if (result.is_object() && result.contains("score")) {
            state = QStringLiteral("finished");
            shown = tr("finished: L2 %1").arg(result["score"].value("l2", 0.0), 0, 'f', 3);
        } else if (const std::string who = base::FolderLock::holder(folder.toStdString()); !who.empty()) {
            // Another process (dtf design, another window) works on it: neither stopped nor failed.
            state = QStringLiteral("busy");
            shown = tr("in use by %1").arg(QString::fromStdString(who));
        } else if (const std::string why = core::DemonstrationDesign::failure(folder.toStdString());
                   !why.empty()) {
            state = QStringLiteral("failed");
            reason = QString::fromStdString(why);
            shown = tr("failed: %1").arg(reason);
        } else {
            state = QStringLiteral("stopped");
            shown = tr("stopped (resumable)");
        }
        QString method;
        if (settings.is_object()) {
            const auto m = core::methodFromKey(settings.value("method", ""));
            method = m ? QString::fromUtf8(core::methodLabel(*m).data()) : QString();
        }
        QString missionName =
            mission.is_object() ? QString::fromStdString(mission.value("name", "")) : QString();
        const bool edited = mission.is_object() && !isBundled(mission);
        if (edited) {
            missionName += tr(" (edited)");
        }
        auto* item = new QTreeWidgetItem(
            this, {QDir(root_).relativeFilePath(folder), missionName, method,
                   settings.is_object() ? QString::number(settings.value("seed", 0LL)) : QString(), shown});
        item->setData(0, kFolderRole, folder);
        item->setData(0, kStateRole, state);
        item->setToolTip(0, folder);
        if (settings.is_object()) {
            item->setToolTip(1, (edited ? tr("Not the bundled mission of this name: ") : QString()) +
                                    QString::fromStdString(settings.value("mission", std::string())));
        }
        if (!reason.isEmpty()) {
            item->setToolTip(4, reason);
        }
        if (folder == keep) {
            setCurrentItem(item);
        }
    }
    for (int c = 0; c < columnCount(); ++c) {
        resizeColumnToContents(c);
    }
}

QString RunList::selectedFolder() const {
    return currentItem() != nullptr ? currentItem()->data(0, kFolderRole).toString() : QString();
}

void RunList::selectFolder(const QString& folder) {
    for (int i = 0; i < topLevelItemCount(); ++i) {
        if (topLevelItem(i)->data(0, kFolderRole).toString() == folder) {
            setCurrentItem(topLevelItem(i));
            return;
        }
    }
}

QStringList RunList::folders() const {
    QStringList out;
    for (int i = 0; i < topLevelItemCount(); ++i) {
        out << topLevelItem(i)->data(0, kFolderRole).toString();
    }
    return out;
}

QString RunList::state(const QString& folder) const {
    for (int i = 0; i < topLevelItemCount(); ++i) {
        if (topLevelItem(i)->data(0, kFolderRole).toString() == folder) {
            return topLevelItem(i)->data(0, kStateRole).toString();
        }
    }
    return {};
}

} // namespace dtf::ui
