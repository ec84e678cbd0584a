// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/RobotPlacement.h"

#include <QWidget>

#include <cstdint>

class QAction;
class QListWidget;
class QTabBar;

namespace dtf::ui {

class ArenaScene;
class ArenaView;
class FeaturePanel;
class MissionDocument;

/// The editor of one mission's demonstrations: a tab per sub-mission with the list of its demonstrations,
/// the arena with the robots of the selected one, and the feature panel. Every edit goes onto the document's
/// undo stack as one command. Its actions (add, remove, reorder, mirror, scatter, ghosts) are exposed for
/// the main window's menus and tool bars.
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
    QTabBar* tabs_;
    QListWidget* list_;
    Actions actions_{};
    bool updating_ = false;
};

} // namespace dtf::ui
