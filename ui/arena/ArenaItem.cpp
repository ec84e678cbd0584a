// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/arena/ArenaItem.h"

#include "ui/ColourPalette.h"
#include "ui/arena/PatchPath.h"

#include <QPainter>
#include <QPainterPath>
#include <QPainterPathStroker>
#include <QPolygonF>

#include <algorithm>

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
    time_ = seconds;
    drawnPatches_ = arena_.patches();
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

void ArenaItem::refresh() {
    // Only what changed is drawn again: a patch dragged repaints the places it left and reached, not the
    // whole floor and every robot over it (each mouse move of a drag comes here).
    std::vector<sim::Colour> colours(arena_.blocks().size(), sim::Colour::Off);
    arena_.schedule().coloursAt(time_, colours.data(), static_cast<int>(colours.size()));
    const std::vector<sim::FloorPatch>& patches = arena_.patches();
    if (colours != colours_) {
        colours_ = std::move(colours);
        drawnPatches_ = patches;
        update();
        return;
    }
    QRectF dirty;
    for (std::size_t i = 0; i < std::max(patches.size(), drawnPatches_.size()); ++i) {
        const bool had = i < drawnPatches_.size(), has = i < patches.size();
        if (had && has && drawnPatches_[i] == patches[i]) {
            continue;
        }
        // A patch changed grey or order repaints where it lies too: its pixels there change.
        if (had) {
            dirty |= patchPath(drawnPatches_[i]).boundingRect();
        }
        if (has) {
            dirty |= patchPath(patches[i]).boundingRect();
        }
    }
    drawnPatches_ = patches;
    if (!dirty.isEmpty()) {
        update(dirty.adjusted(-4.0, -4.0, 4.0, 4.0) & boundingRect()); // antialiased edges
    }
}

void ArenaItem::setSelectedBlocks(const std::set<int>& blocks) {
    if (blocks != selected_) {
        selected_ = blocks;
        update();
    }
}

std::pair<QPointF, QPointF> ArenaItem::blockSegment(std::size_t b) const {
    const double half = 500.0 * sim::Arena::kBlockLength;
    const sim::WallBlock& block = arena_.blocks()[b];
    const sim::Wall& wall = arena_.walls()[static_cast<std::size_t>(block.wall)];
    const sim::Vec2 along = (wall.b - wall.a) * (1.0 / (wall.b - wall.a).length());
    const QPointF c = toScene(block.centre);
    const QPointF outward(-wall.inwardNormal.x * kWallThickness / 2,
                          wall.inwardNormal.y * kWallThickness / 2);
    const QPointF dir(along.x * (half - 4.0), -along.y * (half - 4.0));
    return {c + outward - dir, c + outward + dir};
}

QPointF ArenaItem::blockPoint(int block) const {
    const auto [a, b] = blockSegment(static_cast<std::size_t>(block));
    return (a + b) / 2.0;
}

int ArenaItem::blockAt(QPointF p) const {
    // Within the drawn block's thickness (and a little more, so that a thin ring is easy to hit).
    for (std::size_t b = 0; b < arena_.blocks().size(); ++b) {
        const auto [a, e] = blockSegment(b);
        const QPointF d = e - a;
        const double t = std::clamp(QPointF::dotProduct(p - a, d) / QPointF::dotProduct(d, d), 0.0, 1.0);
        const QPointF q = a + t * d - p;
        if (QPointF::dotProduct(q, q) <= (kWallThickness * 0.9) * (kWallThickness * 0.9)) {
            return static_cast<int>(b);
        }
    }
    return -1;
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
        painter->drawPath(patchPath(patch));
    }
    painter->setClipRect(all);
    // The blocks: each a thick segment just outside its wall, with a thin gap between blocks.
    for (std::size_t b = 0; b < arena_.blocks().size(); ++b) {
        const auto [from, to] = blockSegment(b);
        painter->setPen(QPen(ColourPalette::led(colours_[b]), kWallThickness, Qt::SolidLine, Qt::FlatCap));
        painter->drawLine(from, to);
    }
    // The selected blocks: outlined, so that their colour still shows.
    for (int b : selected_) {
        const auto [from, to] = blockSegment(static_cast<std::size_t>(b));
        QPainterPathStroker stroker;
        stroker.setWidth(kWallThickness + 10.0);
        stroker.setCapStyle(Qt::FlatCap);
        QPainterPath line(from);
        line.lineTo(to);
        painter->setPen(QPen(QColor(0, 110, 230), 5.0));
        painter->setBrush(Qt::NoBrush);
        painter->drawPath(stroker.createStroke(line));
    }
    // The wall line itself.
    painter->setPen(QPen(QColor(40, 40, 40), 3.0));
    painter->setBrush(Qt::NoBrush);
    painter->drawPath(floorOutline_);
    painter->restore();
}

} // namespace dtf::ui
