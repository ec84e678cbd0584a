// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/RunFolder.h"

#include <QDateTime>
#include <QTreeWidget>

#include <map>
#include <optional>
#include <string>

namespace dtf::ui {

/// What the run list shows of the runs: a mission, a method and a state ("" for any of them), and text
/// that the run's row must contain (its folder, mission, method, seed or state, case-insensitive).
struct RunFilter {
    QString mission;
    QString method;
    QString state;
    QString text;
    bool operator==(const RunFilter&) const = default;
};

/// The design runs in a folder, whether started here or by `dtf design --out` (any run folder under it,
/// core::RunFolder): mission, method, seed, their state (finished, stopped (resumable), failed, in use
/// elsewhere, running or queued), the fresh-seed L2 and the date, each column sortable (the L2 and the date
/// as numbers). A run still being written shows what is there.
///
/// A refresh reads a run's files again only when they changed (their size and modification time), so a
/// folder of hundreds of finished designs refreshes in a few milliseconds; a run that is not finished is
/// looked at each time, since its state lives in its lock.
class RunList : public QTreeWidget {
    Q_OBJECT
public:
    enum Column { RunColumn, MissionColumn, MethodColumn, SeedColumn, StateColumn, L2Column, DateColumn };

    explicit RunList(QWidget* parent = nullptr);

    void setRoot(const QString& folder);
    QString root() const { return root_; }
    /// The bundled missions: a run of a mission that differs from the bundled one of its name (edited, or
    /// another mission of the same name) is marked "(edited)", with its mission file in the tooltip.
    void setBundledMissions(const QString& folder);
    /// Rescans the root; `running` and `queued` are folders of jobs of this program.
    void refresh(const QStringList& running = {}, const QStringList& queued = {});

    /// The current run (the one clicked or reached with the keyboard): what the summary, the plot, Replay
    /// and Controller show.
    QString selectedFolder() const;
    void selectFolder(const QString& folder);
    /// Every run selected (extended selection: Ctrl and Shift add to it), in the list's order.
    QStringList selectedFolders() const;
    /// The folders listed (hidden by the filter too), and the state shown for one ("finished", "stopped",
    /// "failed", "running", "queued", or "busy": another process holds the folder's lock).
    QStringList folders() const;
    QString state(const QString& folder) const;
    /// The folders the filter lets through, in the order shown.
    QStringList visibleFolders() const;

    void setFilter(const RunFilter& filter);
    RunFilter filter() const { return filter_; }
    /// The missions and methods of the runs listed, sorted: what a filter can choose.
    QStringList missions() const;
    QStringList methods() const;

    /// What a finished run's files said when last read: its settings and timing (DurationEstimate).
    struct Finished {
        core::DesignSettings settings;
        core::DesignTiming timing;
        QDateTime date;
    };
    std::vector<Finished> finishedWithTiming() const;

    /// How many runs the last refresh read from disk (not from what it knew): a measurement for tests.
    int lastRefreshReads() const { return reads_; }

signals:
    void runActivated(const QString& folder);
    /// The Delete key on the list: the selected runs are to be deleted.
    void deleteRequested();
    /// The rows listed changed (added, removed, or their mission or method).
    void runsChanged();

protected:
    void keyPressEvent(QKeyEvent* e) override;

private:
    struct MissionSeen {
        QDateTime modified; ///< of its mission file when read
        std::string name;
        std::string identity;
    };
    /// What the list knows of a run folder, and the files' stamps it was read from.
    struct Known {
        QString stamp; ///< sizes and times of settings, result, failure and mission files
        bool finished = false;
        std::optional<core::DesignSettings> settings;
        std::optional<core::DesignTiming> timing;
        QString state, shown, reason, mission, missionTip;
        double l2 = 0.0;
        bool hasL2 = false;
        bool edited = false; ///< its mission is not the bundled one of its name
        QDateTime date;
    };
    /// Whether a mission of this name and identity is the bundled mission of its name.
    bool isBundled(const std::string& name, const std::string& identity);
    /// The name and identity of a run's mission, or nullptr when it cannot be read (yet).
    const MissionSeen* missionOf(const core::RunFolder& folder);
    /// Reads what the list shows of a run that is neither running nor queued here.
    Known read(const QString& folder, const QString& stamp);
    QTreeWidgetItem* itemOf(const QString& folder) const;
    bool passes(const QTreeWidgetItem* item) const;
    void applyFilter();

    QString root_;
    QString bundled_;
    RunFilter filter_;
    std::map<std::string, std::string> bundledIdentity_; ///< name -> the bundled mission's identity
    std::map<std::string, MissionSeen> missions_;        ///< by run folder
    std::map<QString, Known> known_;                     ///< by run folder
    std::map<QString, QTreeWidgetItem*> items_;          ///< by run folder
    int reads_ = 0;
};

} // namespace dtf::ui
