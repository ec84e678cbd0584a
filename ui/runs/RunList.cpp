// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/RunList.h"

#include "core/mission/MissionFile.h"
#include "core/mission/MissionIdentity.h"

#include <QDir>
#include <QFileInfo>

#include <optional>

namespace dtf::ui {

namespace {
constexpr int kFolderRole = Qt::UserRole + 1;
constexpr int kStateRole = Qt::UserRole + 2;

} // namespace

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
    bundledIdentity_.clear();
    refresh();
}

bool RunList::isBundled(const std::string& name, const std::string& identity) {
    if (bundled_.isEmpty()) {
        return true; // nothing to compare with: no mark
    }
    auto it = bundledIdentity_.find(name);
    if (it == bundledIdentity_.end()) {
        const QString file = bundled_ + '/' + QString::fromStdString(name) + QStringLiteral(".json");
        std::string id;
        try {
            if (QFileInfo::exists(file)) {
                id = core::missionIdentity(core::MissionFile::load(file.toStdString()));
            }
        } catch (const std::exception&) { // no bundled mission of that name to compare with
        }
        it = bundledIdentity_.emplace(name, id).first;
    }
    return !it->second.empty() && it->second == identity;
}

const RunList::MissionSeen* RunList::missionOf(const core::RunFolder& folder) {
    // Read again only when the file changes: a runs folder of hundreds of designs refreshes at once.
    const QFileInfo file(QString::fromStdString(folder.missionFile()));
    if (!file.exists()) {
        return nullptr;
    }
    const QDateTime modified = file.lastModified();
    auto it = missions_.find(folder.path());
    if (it == missions_.end() || it->second.modified != modified) {
        try {
            const core::Mission m = folder.mission();
            it = missions_
                     .insert_or_assign(folder.path(), MissionSeen{modified, m.name, core::missionIdentity(m)})
                     .first;
        } catch (const std::exception&) {
            return nullptr;
        }
    }
    return &it->second;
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
    for (const core::RunFolder& f : core::RunFolder::under(root_.toStdString())) {
        folders << QString::fromStdString(f.path());
    }
    for (const QString& q : queued + running) { // a job's folder appears when its thread has made it
        if (!folders.contains(q)) {
            folders << q;
        }
    }
    for (const QString& folder : folders) {
        const core::RunFolder run(folder.toStdString());
        QString state, shown, reason;
        std::optional<core::DesignSettings> settings;
        try {
            settings = run.settings();
        } catch (const std::exception&) { // not yet written, or broken: shown without
        }
        if (running.contains(folder)) {
            state = QStringLiteral("running");
            shown = tr("running");
        } else if (queued.contains(folder)) {
            state = QStringLiteral("queued");
            shown = tr("queued");
        } else {
            const core::RunState s = run.state();
            state = QString::fromUtf8(core::stateKey(s).data());
            switch (s) {
            case core::RunState::Finished:
                try {
                    shown = tr("finished: L2 %1").arg(run.result().score.l2, 0, 'f', 3);
                } catch (const std::exception& e) {
                    state = QStringLiteral("failed");
                    reason = QString::fromUtf8(e.what());
                    shown = tr("broken: %1").arg(reason);
                }
                break;
            case core::RunState::InUse:
            case core::RunState::Running: // held here, but by none of this program's jobs
                // Another process (dtf design, another window) works on it: neither stopped nor failed.
                state = QStringLiteral("busy");
                shown = tr("in use by %1").arg(QString::fromStdString(run.holder()));
                break;
            case core::RunState::Failed:
                reason = QString::fromStdString(run.failure());
                shown = tr("failed: %1").arg(reason);
                break;
            case core::RunState::Stopped:
            case core::RunState::Empty:
                shown = tr("stopped (resumable)");
                break;
            }
        }
        const QString method =
            settings ? QString::fromUtf8(core::methodLabel(settings->method).data()) : QString();
        const MissionSeen* mission = missionOf(run);
        QString missionName = mission != nullptr ? QString::fromStdString(mission->name) : QString();
        const bool edited = mission != nullptr && !isBundled(mission->name, mission->identity);
        if (edited) {
            missionName += tr(" (edited)");
        }
        auto* item =
            new QTreeWidgetItem(this, {QDir(root_).relativeFilePath(folder), missionName, method,
                                       settings ? QString::number(settings->seed) : QString(), shown});
        item->setData(0, kFolderRole, folder);
        item->setData(0, kStateRole, state);
        item->setToolTip(0, folder);
        if (settings) {
            const QString file = settings->missionPath.empty()
                                     ? tr("unsaved edits, not a file")
                                     : QString::fromStdString(settings->missionPath);
            item->setToolTip(1, (edited ? tr("Not the bundled mission of this name: ") : QString()) + file);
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
