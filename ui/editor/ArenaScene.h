// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/RobotPlacement.h"

#include <QGraphicsScene>

#include <vector>

class QGraphicsEllipseItem;
class QGraphicsPathItem;

namespace dtf::ui {

class ArenaItem;
class MissionDocument;
class RobotItem;

/// The arena and the robots of one demonstration. Mouse drags and arrow keys become MoveRobots commands on
/// the document (one per drag); the robot items only follow the document's robotsChanged signal. Robots stop
/// at the nearest allowed place (core/mission/RobotPlacement.h) and the reason goes out as statusMessage.
/// In the region tools, the mouse draws a disc (press at the centre, drag the radius) or a polygon (click the
/// corners, double-click or Enter to close) and regionDrawn hands it on.
class ArenaScene : public QGraphicsScene {
    Q_OBJECT
public:
    enum class Tool { Select, DrawDisc, DrawPolygon };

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

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    void rebuildArena();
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
    ArenaItem* arenaItem_ = nullptr;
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
    std::vector<sim::Vec2> polygon_;
    sim::Vec2 discCentre_;
};

} // namespace dtf::ui
