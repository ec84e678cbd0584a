// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/FloorPatch.h"

#include <QGraphicsItem>

#include <optional>
#include <vector>

namespace dtf::ui {

/// The handles of the floor patch (or start region) selected in the editor's arena mode, drawn over it: a
/// disc's rim, a rectangle's corners and the knob that turns it, a polygon's vertices; and its outline.
/// Handles keep their size on screen whatever the zoom. The scene asks which handle is under the mouse.
class ShapeHandles : public QGraphicsItem {
public:
    enum class Kind { Radius, Corner, Turn, Vertex };
    struct Handle {
        Kind kind;
        std::size_t index; ///< the corner or vertex
        QPointF at;        ///< scene coordinates
    };
    /// Half the side of a handle on screen, pixels.
    static constexpr double kPixels = 6.0;
    /// How far the turning knob stands beyond a rectangle's edge, metres.
    static constexpr double kTurnReach = 0.08;

    ShapeHandles();
    void setPatch(std::optional<sim::FloorPatch> patch);
    const std::optional<sim::FloorPatch>& patch() const { return shape_; }
    const std::vector<Handle>& handles() const { return handles_; }
    /// The handle within kPixels (+2) of `scenePos` at `pixelsPerUnit` screen pixels per scene unit.
    std::optional<Handle> handleAt(QPointF scenePos, double pixelsPerUnit) const;
    /// The edge of a polygon within a few pixels of `scenePos`: the index of its first vertex.
    std::optional<std::size_t> edgeAt(QPointF scenePos, double pixelsPerUnit) const;

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    std::optional<sim::FloorPatch> shape_;
    std::vector<Handle> handles_;
    QRectF bounds_;
};

} // namespace dtf::ui
