// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/RunFolder.h"

#include <QDateTime>
#include <QTreeWidget>

#include <map>
#include <string>

namespace dtf::ui {

/// The design runs in a folder, whether started here or by `dtf design --out` (any run folder under it,
/// core::RunFolder): mission, method, seed, and their state: finished (with the fresh-seed L2), stopped
/// (resumable), failed, in use elsewhere, running or queued. A run still being written shows what is there.
class RunList : public QTreeWidget {
    Q_OBJECT
public:
    explicit RunList(QWidget* parent = nullptr);

    void setRoot(const QString& folder);
    QString root() const { return root_; }
    /// The bundled missions: a run of a mission that differs from the bundled one of its name (edited, or
    /// another mission of the same name) is marked "(edited)", with its mission file in the tooltip.
    void setBundledMissions(const QString& folder);
    /// Rescans the root; `running` and `queued` are folders of jobs of this program.
    void refresh(const QStringList& running = {}, const QStringList& queued = {});

    QString selectedFolder() const;
    void selectFolder(const QString& folder);
    /// The folders listed, and the state shown for one ("finished", "stopped", "failed", "running",
    /// "queued", or "busy": another process holds the folder's lock).
    QStringList folders() const;
    QString state(const QString& folder) const;

signals:
    void runActivated(const QString& folder);

private:
    struct MissionSeen {
        QDateTime modified; ///< of its mission file when read
        std::string name;
        std::string identity;
    };
    /// Whether a mission of this name and identity is the bundled mission of its name.
    bool isBundled(const std::string& name, const std::string& identity);
    /// The name and identity of a run's mission, or nullptr when it cannot be read (yet).
    const MissionSeen* missionOf(const core::RunFolder& folder);

    QString root_;
    QString bundled_;
    std::map<std::string, std::string> bundledIdentity_; ///< name -> the bundled mission's identity
    std::map<std::string, MissionSeen> missions_;        ///< by run folder
};

} // namespace dtf::ui
