// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/RobotPlacement.h"
#include "ui/editor/ShapeHandles.h"

#include <QGraphicsScene>

#include <functional>
#include <optional>
#include <set>
#include <vector>

class QGraphicsEllipseItem;
class QGraphicsPathItem;
class QGraphicsRectItem;

namespace dtf::ui {

class ArenaItem;
class MissionDocument;
class RobotItem;
class StartItem;

/// The arena and the robots of one demonstration. Mouse drags and arrow keys become MoveRobots commands on
/// the document (one per drag); the robot items only follow the document's robotsChanged signal. Robots stop
/// at the nearest allowed place (core/mission/RobotPlacement.h) and the reason goes out as statusMessage.
/// In the region tools, the mouse draws a disc (press at the centre, drag the radius), a rectangle (press at
/// a corner, drag to the opposite one) or a polygon (click the corners, double-click or Enter to close) and
/// regionDrawn hands it on.
///
/// In the arena mode the mouse edits the arena instead: a click selects a floor patch (the topmost under it),
/// the start region or a wall block (Shift: the blocks from the last one clicked along the ring; Ctrl: adds
/// or removes one; a rubber band from the floor or outside: the blocks in it). Dragging a patch moves it, its
/// handles resize, turn or reshape it, a fixed start pose drags like a robot; each drag is one EditFloor or
/// EditStart command. A patch stops where the rules of core/mission/MissionRules.h stop it, and the reason,
/// naming the patch, goes out as statusMessage. Double-click on a polygon's edge adds a vertex there, on a
/// vertex removes it; Delete asks to delete the patch, the arrow keys nudge it.
class ArenaScene : public QGraphicsScene {
    Q_OBJECT
public:
    enum class Tool { Select, DrawDisc, DrawPolygon, DrawRectangle };
    enum class Mode { Demonstrations, Arena };

    explicit ArenaScene(QObject* parent = nullptr);
    ~ArenaScene() override;

    /// Shows demonstration `demo` of sub-mission `sub` of `document` (demo -1: none).
    void setDocument(MissionDocument* document);
    void showDemonstration(int sub, int demo);
    int currentSubMission() const { return sub_; }
    int currentDemonstration() const { return demo_; }

    /// The demonstrations of the other sub-missions, drawn faintly.
    void setGhostsVisible(bool visible);
    /// Wall colours at this time (seconds).
    void setTime(double seconds);

    void setTool(Tool tool);
    Tool tool() const { return tool_; }
    void setMode(Mode mode);
    Mode mode() const { return mode_; }
    double time() const { return time_; }

    /// The floor patch selected in the arena mode (-1: none), and whether the start region is.
    int selectedPatch() const { return selectedPatch_; }
    void selectPatch(int index);
    bool startRegionSelected() const { return startSelected_; }
    void selectStartRegion(bool selected);
    /// The wall blocks selected in the arena mode.
    const std::set<int>& selectedBlocks() const { return selectedBlocks_; }
    void selectBlocks(const std::set<int>& blocks);
    ArenaItem* arenaItem() const { return arenaItem_; }
    StartItem* startItem() const { return startItem_; }
    ShapeHandles* handles() const { return handles_; }
    /// Screen pixels per scene unit (mm) in the first view; 1 without one.
    double pixelsPerUnit() const;

    /// Indices (0-based) of the selected robots, in order; selecting replaces the selection.
    std::vector<int> selectedRobots() const;
    void selectRobots(const std::vector<int>& indices);
    RobotItem* robotItem(int index) const;
    /// The rectangle to fit in a view: the arena with its walls.
    QRectF arenaRect() const;

    /// Moves the selection by `delta` metres as one undo step (arrow keys).
    void nudgeSelection(sim::Vec2 delta);

signals:
    void statusMessage(const QString& text);
    void regionDrawn(const core::Region& region);
    /// The selection of the arena mode changed: a patch or the start region, or the blocks.
    void patchSelectionChanged(int patch);
    void blockSelectionChanged();
    /// The tool was set (back to Select too: a drawing was finished or cancelled with Esc).
    void toolChanged(Tool tool);
    /// Delete was pressed on a selected patch.
    void deletePatchRequested();

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    /// What a drag of the arena mode changes.
    enum class Drag { None, Shape, Handle, Pose, Band };

    void rebuildArena();
    void refreshShapes();
    void arenaPress(QGraphicsSceneMouseEvent* event);
    void arenaMove(QGraphicsSceneMouseEvent* event);
    void arenaDoubleClick(QGraphicsSceneMouseEvent* event);
    bool arenaKey(QKeyEvent* event);
    /// The selected shape (patch or start region) as it is in the document.
    std::optional<sim::FloorPatch> selectedShape() const;
    /// Applies edit(t) to the selected shape (farthest allowed for a patch; all or nothing for the start
    /// region) as one step of the drag `gesture` (0: a step of its own).
    void editShape(const std::function<sim::FloorPatch(double)>& edit, const QString& text, int gesture);
    void clickBlock(int block, Qt::KeyboardModifiers modifiers);
    void setBand(QPointF from, QPointF to);
    void rebuildRobots();
    void rebuildGhosts();
    void updatePositions();
    void dragTo(QPointF scenePos);
    void finishPolygon();
    void cancelRegion();

    MissionDocument* document_ = nullptr;
    int sub_ = 0, demo_ = -1;
    bool ghostsVisible_ = false;
    double time_ = 0.0;
    Tool tool_ = Tool::Select;
    Mode mode_ = Mode::Demonstrations;
    ArenaItem* arenaItem_ = nullptr;
    StartItem* startItem_ = nullptr;
    ShapeHandles* handles_ = nullptr;
    QGraphicsRectItem* band_ = nullptr;
    int selectedPatch_ = -1;
    bool startSelected_ = false;
    std::set<int> selectedBlocks_, bandBefore_;
    int blockAnchor_ = -1;
    Drag arenaDrag_ = Drag::None;
    std::optional<ShapeHandles::Handle> dragHandle_;
    std::optional<sim::FloorPatch> shapeBefore_;
    int dragPose_ = -1;
    std::vector<RobotItem*> robots_;
    std::vector<RobotItem*> ghosts_;

    // The drag under way: the positions when it began, the moving robots, where the mouse was pressed.
    bool dragging_ = false;
    std::vector<sim::Vec2> dragStart_;
    std::vector<int> dragMoving_;
    QPointF pressPoint_;
    int gesture_ = 0; // a new id per drag, so that its moves merge into one undo step

    // The region being drawn.
    QGraphicsEllipseItem* discPreview_ = nullptr;
    QGraphicsPathItem* polygonPreview_ = nullptr;
    QGraphicsRectItem* rectanglePreview_ = nullptr;
    std::vector<sim::Vec2> polygon_;
    sim::Vec2 discCentre_;
};

} // namespace dtf::ui
