// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/arena/ArenaItem.h"

#include "ui/ColourPalette.h"

#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>

namespace dtf::ui {

QPointF toScene(sim::Vec2 p) {
    return {1000.0 * p.x, -1000.0 * p.y};
}

sim::Vec2 fromScene(QPointF p) {
    return {p.x() / 1000.0, -p.y() / 1000.0};
}

ArenaItem::ArenaItem(const sim::Arena& arena) : arena_(arena) {
    QPolygonF hexagon;
    for (const sim::Vec2& v : arena.vertices()) {
        hexagon << toScene(v);
    }
    floorOutline_.addPolygon(hexagon);
    floorOutline_.closeSubpath();
    setZValue(-10.0);
    setCacheMode(DeviceCoordinateCache); // the floor and walls change only with the time shown
    setTime(0.0);
}

void ArenaItem::setTime(double seconds) {
    colours_.assign(arena_.blocks().size(), sim::Colour::Off);
    arena_.schedule().coloursAt(seconds, colours_.data(), static_cast<int>(colours_.size()));
    update();
}

void ArenaItem::setColours(const std::vector<sim::Colour>& colours) {
    if (colours.size() == colours_.size() && colours != colours_) {
        colours_ = colours;
        update();
    }
}

QRectF ArenaItem::boundingRect() const {
    return floorOutline_.boundingRect().adjusted(-2 * kWallThickness, -2 * kWallThickness, 2 * kWallThickness,
                                                 2 * kWallThickness);
}

void ArenaItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->save();
    painter->setPen(Qt::NoPen);
    painter->setBrush(ColourPalette::floor(arena_.backgroundGrey()));
    painter->drawPath(floorOutline_);
    painter->setClipPath(floorOutline_);
    const QRectF all = boundingRect();
    for (const sim::FloorPatch& patch : arena_.patches()) {
        painter->setBrush(ColourPalette::floor(patch.grey()));
        switch (patch.kind()) {
        case sim::FloorPatch::Kind::Disc: {
            const double r = 1000.0 * patch.radius();
            painter->drawEllipse(toScene(patch.centre()), r, r);
            break;
        }
        case sim::FloorPatch::Kind::Polygon: {
            QPolygonF poly;
            for (const sim::Vec2& v : patch.vertices()) {
                poly << toScene(v);
            }
            painter->drawPolygon(poly);
            break;
        }
        case sim::FloorPatch::Kind::HalfPlane: {
            // normal . p >= offset: a large square on that side, clipped to the arena.
            const sim::Vec2 n = patch.normal();
            const sim::Vec2 foot = n * patch.offset();
            const sim::Vec2 along{-n.y, n.x};
            const double big = 10.0;
            QPolygonF poly;
            poly << toScene(foot + along * big) << toScene(foot + along * big + n * big)
                 << toScene(foot - along * big + n * big) << toScene(foot - along * big);
            painter->drawPolygon(poly);
            break;
        }
        }
    }
    painter->setClipRect(all);
    // The blocks: each a thick segment just outside its wall, with a thin gap between blocks.
    const double half = 500.0 * sim::Arena::kBlockLength;
    for (std::size_t b = 0; b < arena_.blocks().size(); ++b) {
        const sim::WallBlock& block = arena_.blocks()[b];
        const sim::Wall& wall = arena_.walls()[static_cast<std::size_t>(block.wall)];
        const sim::Vec2 along = (wall.b - wall.a) * (1.0 / (wall.b - wall.a).length());
        const QPointF c = toScene(block.centre);
        const QPointF outward(-wall.inwardNormal.x * kWallThickness / 2,
                              wall.inwardNormal.y * kWallThickness / 2);
        const QPointF dir(along.x * (half - 4.0), -along.y * (half - 4.0));
        QPen pen(ColourPalette::led(colours_[b]), kWallThickness, Qt::SolidLine, Qt::FlatCap);
        painter->setPen(pen);
        painter->drawLine(c + outward - dir, c + outward + dir);
    }
    // The wall line itself.
    painter->setPen(QPen(QColor(40, 40, 40), 3.0));
    painter->setBrush(Qt::NoBrush);
    painter->drawPath(floorOutline_);
    painter->restore();
}

} // namespace dtf::ui
