// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/Mission.h"
#include "core/mission/RobotPlacement.h"
#include "sim/arena/Colour.h"
#include "sim/arena/FloorPatch.h"

#include <QWidget>

#include <set>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace dtf::ui {

class ArenaScene;
class MissionDocument;
class WallTimeline;

/// The editor's arena mode: the mission's name, its floor patches (add a disc, rectangle or polygon by
/// drawing it; name, grey level, order, delete), its walls (the selected blocks recoloured from a time on,
/// with the timeline under the arena), its start (uniform, in a drawn disc or polygon, or fixed poses) and
/// its sub-missions (one or two: label, description, end). Every edit is one undo command on the document;
/// a refused one changes nothing and says in the status bar which patch, block or sub-mission and why, in
/// the words of core/mission/MissionRules.h, which the mission file's reader uses too. The arena scene does
/// the mouse's part (selection, handles, drags).
class ArenaPanel : public QWidget {
    Q_OBJECT
public:
    enum class PatchKind { Disc, Rectangle, Polygon };
    enum class StartKind { Uniform, Disc, Polygon, Fixed };

    ArenaPanel(ArenaScene* scene, WallTimeline* timeline, QWidget* parent = nullptr);

    void setDocument(MissionDocument* document);

    // The edits, as the widgets and the tests call them; false (and the reason in the status bar) when
    // refused.
    /// Arms the scene's drawing tool for a new patch (the next drawn region becomes it).
    void drawPatch(PatchKind kind);
    /// A new patch from a drawn region: a disc, the rectangle bounding a drawn rectangle's corners, or a
    /// polygon. Named "<kind> N", white, black or light grey by kind.
    bool addPatch(const core::Region& region, PatchKind kind);
    bool addPatch(sim::FloorPatch patch);
    /// Patch `index` replaced by a reshaped one (what a drag of its handles ends with,
    /// core/mission/PatchEdits.h).
    bool reshapePatch(int index, sim::FloorPatch patch, const QString& text);
    void deletePatch(int index);
    void movePatch(int index, int by);
    bool renamePatch(int index, const QString& name);
    bool setPatchGrey(int index, double grey);
    /// The blocks show `colour` from `from` seconds to the end of the run.
    bool paintBlocks(const std::set<int>& blocks, double from, sim::Colour colour);
    /// The change of the walls at `from` seconds moved to `to` (clamped between its neighbours, with the
    /// reason); the steps of one drag (`gesture` > 0) are one undo step.
    bool moveWallChange(double from, double to, int gesture = 0);
    /// Arms the drawing tool for a start region (disc or polygon), or sets a uniform start or fixed poses
    /// (the robots in a grid at the centre, facing +x).
    void setStartKind(StartKind kind);
    bool setStartRegion(const sim::FloorPatch& region);
    /// One or two sub-missions: a second one is appended (60 s more, one demonstration in a grid); the
    /// last one is removed with its demonstrations.
    bool setSubMissionCount(int count);
    bool setSubMission(int k, const QString& label, const QString& description, double end);
    void renameMission(const QString& name, const QString& description);

    struct Widgets {
        QLineEdit *missionName, *missionDescription;
        QListWidget* patches;
        QPushButton *addDisc, *addRectangle, *addPolygon, *up, *down, *remove;
        QLineEdit* patchName;
        QComboBox* patchColour;
        QDoubleSpinBox* patchGrey;
        QLabel* blocks;
        QPushButton* allBlocks;
        QComboBox* wallColour;
        QDoubleSpinBox* wallFrom;
        QPushButton* paint;
        QComboBox* startKind;
        QPushButton* editStart;
        QLabel* startText;
        QSpinBox* subMissionCount;
        QLineEdit* label[2];
        QLineEdit* description[2];
        QDoubleSpinBox* end[2];
    };
    const Widgets& widgets() const { return w_; }

signals:
    void statusMessage(const QString& text, int timeoutMs = 0);

private:
    void refreshPatches();
    void refreshPatchProperties();
    void refreshBlocks();
    void refreshStart();
    void refreshSubMissions();
    void refused(const QString& text);
    /// Applies candidate sub-missions and duration when the rules accept them; a refusal names sub-mission
    /// `edited` first when it breaks a rule.
    bool editSubMissions(std::vector<core::SubMission> subs, double duration, const QString& text,
                         int edited = -1);

    MissionDocument* document_ = nullptr;
    ArenaScene* scene_;
    WallTimeline* timeline_;
    Widgets w_{};
    bool updating_ = false;
    // What the next region drawn in the scene is for.
    enum class Drawing { Nothing, Patch, StartRegion } drawing_ = Drawing::Nothing;
    PatchKind drawingKind_ = PatchKind::Disc;
    StartKind drawingStart_ = StartKind::Disc;
    // The wall change being dragged on the timeline: its drag's id and the schedule when it began.
    int wallGesture_ = 0;
    std::vector<sim::WallSchedule::Event> wallsAtDragStart_;
};

} // namespace dtf::ui
