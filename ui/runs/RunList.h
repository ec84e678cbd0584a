// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QTreeWidget>
#include <nlohmann/json.hpp>

#include <map>
#include <string>

namespace dtf::ui {

/// A run folder's JSON file (settings.json, mission.json, result.json), or null when it is not there (yet)
/// or does not parse: the run views show what is there and never fail on a run still being written.
nlohmann::json readRunFile(const QString& folder, const char* name);

/// The design runs in a folder, whether started here or by `dtf design --out` (any sub-folder holding a
/// settings.json of a design): mission, method, seed, and their state: finished (with the fresh-seed L2),
/// stopped (resumable), running or queued.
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
    /// Whether a run's mission (its mission.json) is the bundled mission of its name.
    bool isBundled(const nlohmann::json& mission);

    QString root_;
    QString bundled_;
    std::map<std::string, std::string>
        bundledText_; ///< name -> the bundled mission, as MissionFile writes it
};

} // namespace dtf::ui
