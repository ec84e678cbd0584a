// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/Mission.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <memory>
#include <vector>

namespace dtf::ui {

/// A mission open in the editor: the core::Mission value, the file it came from and the undo stack of its
/// edits. The document is the single source of truth: undo commands change it through the mutators below,
/// and every view redraws from its signals (it never edits a view directly).
class MissionDocument : public QObject {
    Q_OBJECT
public:
    /// A new, unsaved document (filePath empty).
    explicit MissionDocument(core::Mission mission, QString filePath = {}, QObject* parent = nullptr);

    /// Reads a mission file; throws core::MissionFileError with the loader's one-line message.
    static std::unique_ptr<MissionDocument> load(const QString& path);
    /// Writes the mission atomically to path and, on success, makes it the document's file and marks the
    /// document saved. Throws std::runtime_error naming the file and the problem; the document then stays
    /// unsaved.
    void save(const QString& path);

    const core::Mission& mission() const { return mission_; }
    const sim::Arena& arena() const { return arena_; }
    QString filePath() const { return filePath_; }
    /// The file name without folder, or "untitled" for a new mission.
    QString displayName() const;
    QUndoStack* undoStack() { return &undoStack_; }

    /// Unsaved changes: edits since the last save, or a document restored from a recovery file.
    bool isModified() const { return !undoStack_.isClean() || restored_; }
    /// Marks a document restored from a recovery file as unsaved until it is saved.
    void markRestored();

    int subMissionCount() const { return static_cast<int>(mission_.subMissions.size()); }
    int demonstrationCount(int sub) const;
    const std::vector<sim::Vec2>& robots(int sub, int demo) const;

    // Mutators, for the undo commands (ui/editor/*.h) only: each emits the matching signal.
    void setRobots(int sub, int demo, const std::vector<sim::Vec2>& robots);
    void insertDemonstration(int sub, int index, core::Demonstration d);
    core::Demonstration takeDemonstration(int sub, int index);
    void moveDemonstration(int sub, int from, int to);
    /// The arena's floor patches, wall schedule and start; the sub-missions (with their demonstrations) and
    /// the mission's duration; its name and description.
    void setFloor(std::vector<sim::FloorPatch> floor);
    void setWalls(std::vector<sim::WallSchedule::Event> walls);
    void setStart(sim::StartDistribution start);
    void setSubMissions(std::vector<core::SubMission> subMissions, double duration);
    void setTitle(std::string name, std::string description);

signals:
    /// The robots of one demonstration moved.
    void robotsChanged(int sub, int demo);
    /// Demonstrations of a sub-mission were added, removed or reordered; `current` is the one to show.
    void demonstrationsChanged(int sub, int current);
    /// The floor patches changed (so did the arena and every demonstration's features).
    void floorChanged();
    /// The wall schedule changed.
    void wallsChanged();
    void startChanged();
    /// Sub-missions were added or removed, or their labels, descriptions or ends changed (and the duration).
    void subMissionsChanged();
    void titleChanged();
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);
    /// After any change of the mission (for autosave).
    void contentChanged();

private:
    core::SubMission& subMission(int sub);

    core::Mission mission_;
    sim::Arena arena_;
    QString filePath_;
    QUndoStack undoStack_;
    bool restored_ = false;
};

} // namespace dtf::ui
