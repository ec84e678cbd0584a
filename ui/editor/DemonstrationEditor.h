// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/RobotPlacement.h"

#include <QWidget>

#include <cstdint>

class QAction;
class QListWidget;
class QTabBar;
class QTabWidget;

namespace dtf::ui {

class ArenaPanel;
class ArenaScene;
class ArenaView;
class FeaturePanel;
class MissionDocument;
class WallTimeline;

/// The editor of one mission: in its demonstrations mode a tab per sub-mission with the list of its
/// demonstrations, the arena with the robots of the selected one, and the feature panel; in its arena mode
/// the arena itself (ArenaPanel: floor patches, walls with the timeline under the arena, start,
/// sub-missions). Every edit goes onto the document's undo stack as one command. Its actions (add, remove,
/// reorder, mirror, scatter, ghosts) are exposed for the main window's menus and tool bars.
class DemonstrationEditor : public QWidget {
    Q_OBJECT
public:
    explicit DemonstrationEditor(QWidget* parent = nullptr);
    ~DemonstrationEditor() override;

    void setDocument(MissionDocument* document);
    MissionDocument* document() const { return document_; }

    int currentSubMission() const { return sub_; }
    int currentDemonstration() const { return demo_; }
    void setCurrent(int sub, int demo);

    ArenaScene* scene() const { return scene_; }
    ArenaView* view() const { return view_; }
    FeaturePanel* featurePanel() const { return features_; }
    ArenaPanel* arenaPanel() const { return arena_; }
    WallTimeline* timeline() const { return timeline_; }

    /// The arena mode (the "Arena" page beside "Demonstrations"): the mouse edits the arena, the timeline
    /// shows under it and sets the time the walls are drawn at.
    void setArenaMode(bool on);
    bool arenaMode() const;

    // The edits, as the actions and tests call them.
    void addEmptyDemonstration();
    void addRandomDemonstration();
    void addCopyOfDemonstration();
    void removeDemonstration();
    void moveDemonstration(int by);
    void mirror(core::MirrorAxis axis);
    /// Scatters all robots of the current demonstration inside region (one undo step); a region too small
    /// for them is refused with the reason in the status bar.
    void scatterIn(const core::Region& region);

    /// Seeds the random layouts (tests make them repeatable).
    void setRandomSeed(std::uint64_t seed) { seed_ = seed; }

    struct Actions {
        QAction *addEmpty, *addRandom, *addCopy, *remove, *moveUp, *moveDown, *mirrorLeftRight, *mirrorUpDown,
            *scatterDisc, *scatterPolygon, *showGhosts, *selectAll;
    };
    const Actions& actions() const { return actions_; }
    /// Whether the editing actions may act: only while the editor is the tab shown (the main window says),
    /// so that no shortcut or toolbar button changes a demonstration one cannot see.
    void setEditingActive(bool active);
    bool editingActive() const { return active_; }

signals:
    void statusMessage(const QString& text, int timeoutMs = 0);
    void currentChanged(int sub, int demo);

private:
    void createActions();
    void rebuildTabs();
    void rebuildList();
    void updateActions();
    std::vector<sim::Vec2> randomLayout(const core::Region& region);

    MissionDocument* document_ = nullptr;
    int sub_ = 0, demo_ = -1;
    bool active_ = true;
    std::uint64_t seed_ = 0;
    ArenaScene* scene_;
    ArenaView* view_;
    FeaturePanel* features_;
    WallTimeline* timeline_;
    ArenaPanel* arena_;
    QTabWidget* modes_;
    QTabBar* tabs_;
    QListWidget* list_;
    Actions actions_{};
    bool updating_ = false;
};

} // namespace dtf::ui
