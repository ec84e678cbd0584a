// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/ShapeHandles.h"

#include "ui/arena/ArenaItem.h"
#include "ui/arena/PatchPath.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace dtf::ui {

namespace {
const QColor kHandleColour(0, 110, 230);

double squared(QPointF d) {
    return QPointF::dotProduct(d, d);
}
} // namespace

ShapeHandles::ShapeHandles() {
    setZValue(30.0); // over everything, robots included
    setAcceptedMouseButtons(Qt::NoButton);
}

void ShapeHandles::setPatch(std::optional<sim::FloorPatch> patch) {
    prepareGeometryChange();
    shape_ = std::move(patch);
    handles_.clear();
    bounds_ = {};
    if (!shape_) {
        update();
        return;
    }
    const sim::FloorPatch& p = *shape_;
    switch (p.kind()) {
    case sim::FloorPatch::Kind::Disc:
        for (std::size_t k = 0; k < 4; ++k) {
            const double a = M_PI / 2.0 * static_cast<double>(k);
            handles_.push_back(
                {Kind::Radius, k, toScene(p.centre() + sim::Vec2{std::cos(a), std::sin(a)} * p.radius())});
        }
        break;
    case sim::FloorPatch::Kind::Polygon:
        for (std::size_t i = 0; i < p.vertices().size(); ++i) {
            handles_.push_back({p.isRectangle() ? Kind::Corner : Kind::Vertex, i, toScene(p.vertices()[i])});
        }
        if (p.isRectangle()) {
            const sim::Vec2 up{-std::sin(p.angle()), std::cos(p.angle())};
            handles_.push_back({Kind::Turn, 0, toScene(p.centre() + up * (0.5 * p.size().y + kTurnReach))});
        }
        break;
    case sim::FloorPatch::Kind::HalfPlane:
        break;
    }
    bounds_ = p.kind() == sim::FloorPatch::Kind::HalfPlane ? QRectF() : patchPath(p).boundingRect();
    for (const Handle& h : handles_) {
        bounds_ |= QRectF(h.at - QPointF(1, 1), QSizeF(2, 2));
    }
    bounds_.adjust(-60, -60, 60, 60); // the handles' own size on screen, at any sensible zoom
    update();
}

std::optional<ShapeHandles::Handle> ShapeHandles::handleAt(QPointF scenePos, double pixelsPerUnit) const {
    const double reach = (kPixels + 2.0) / pixelsPerUnit;
    std::optional<Handle> best;
    double bestDistance = reach * reach;
    for (const Handle& h : handles_) {
        const double d = squared(h.at - scenePos);
        if (d <= bestDistance) {
            bestDistance = d;
            best = h;
        }
    }
    return best;
}

std::optional<std::size_t> ShapeHandles::edgeAt(QPointF scenePos, double pixelsPerUnit) const {
    if (!shape_ || shape_->kind() != sim::FloorPatch::Kind::Polygon || shape_->isRectangle()) {
        return std::nullopt;
    }
    const auto& v = shape_->vertices();
    const double reach = 5.0 / pixelsPerUnit;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const QPointF a = toScene(v[i]), b = toScene(v[(i + 1) % v.size()]);
        const QPointF d = b - a;
        const double t = std::clamp(QPointF::dotProduct(scenePos - a, d) / squared(d), 0.0, 1.0);
        if (squared(a + t * d - scenePos) <= reach * reach) {
            return i;
        }
    }
    return std::nullopt;
}

QRectF ShapeHandles::boundingRect() const {
    return bounds_;
}

void ShapeHandles::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    if (!shape_) {
        return;
    }
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing);
    const double scale = std::max(1e-6, painter->worldTransform().m11());
    const double side = kPixels / scale;
    QPen outline(kHandleColour, 2.0);
    outline.setCosmetic(true);
    painter->setPen(outline);
    painter->setBrush(Qt::NoBrush);
    if (shape_->kind() != sim::FloorPatch::Kind::HalfPlane) {
        painter->drawPath(patchPath(*shape_));
    }
    if (shape_->isRectangle()) {
        const sim::Vec2 up{-std::sin(shape_->angle()), std::cos(shape_->angle())};
        painter->drawLine(toScene(shape_->centre() + up * (0.5 * shape_->size().y)), handles_.back().at);
    }
    for (const Handle& h : handles_) {
        painter->setBrush(h.kind == Kind::Turn ? kHandleColour : QColor(Qt::white));
        if (h.kind == Kind::Turn || h.kind == Kind::Radius) {
            painter->drawEllipse(h.at, side, side);
        } else {
            painter->drawRect(QRectF(h.at - QPointF(side, side), QSizeF(2 * side, 2 * side)));
        }
    }
    painter->restore();
}

} // namespace dtf::ui
