// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Arena.h"

#include <QGraphicsItem>

#include <set>
#include <vector>

namespace dtf::ui {

/// Scene coordinates are millimetres with y pointing down: the arena's (x, y) in metres is
/// (1000 x, -1000 y) in the scene, so the arena looks as in the paper's figures.
QPointF toScene(sim::Vec2 p);
sim::Vec2 fromScene(QPointF p);

/// The arena drawn to scale from its geometry: the floor (background grey, then each patch in order, clipped
/// to the walls) and the wall blocks in their colours at a chosen time, the selected ones outlined.
class ArenaItem : public QGraphicsItem {
public:
    explicit ArenaItem(const sim::Arena& arena);

    /// Wall colours as the schedule gives them at `seconds`.
    void setTime(double seconds);
    double time() const { return time_; }
    /// Wall colours as given (a replay's frame), one per block.
    void setColours(const std::vector<sim::Colour>& colours);
    /// Draws again after the arena it shows changed (its floor or schedule): the whole item when the walls'
    /// colours changed, else only where a patch was or now is.
    void refresh();
    /// The blocks drawn outlined (selected in the editor).
    void setSelectedBlocks(const std::set<int>& blocks);
    /// The block drawn at this scene point, or -1.
    int blockAt(QPointF scenePos) const;
    /// Where block b is drawn (its middle, scene coordinates).
    QPointF blockPoint(int block) const;

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    /// Thickness of the drawn wall blocks outside the arena (mm).
    static constexpr double kWallThickness = 25.0;

private:
    /// The drawn block's two ends (scene coordinates).
    std::pair<QPointF, QPointF> blockSegment(std::size_t b) const;

    const sim::Arena& arena_;
    QPainterPath floorOutline_;
    std::vector<sim::Colour> colours_;
    std::set<int> selected_;
    std::vector<sim::FloorPatch> drawnPatches_; // as last drawn, so that refresh() repaints what changed
    double time_ = 0.0;
};

} // namespace dtf::ui
