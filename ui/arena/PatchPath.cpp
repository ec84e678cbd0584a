// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/arena/PatchPath.h"

#include "ui/arena/ArenaItem.h"

#include <QPolygonF>

namespace dtf::ui {

QPainterPath patchPath(const sim::FloorPatch& patch) {
    QPainterPath path;
    switch (patch.kind()) {
    case sim::FloorPatch::Kind::Disc: {
        const double r = 1000.0 * patch.radius();
        path.addEllipse(toScene(patch.centre()), r, r);
        break;
    }
    case sim::FloorPatch::Kind::Polygon: {
        QPolygonF poly;
        for (const sim::Vec2& v : patch.vertices()) {
            poly << toScene(v);
        }
        path.addPolygon(poly);
        path.closeSubpath();
        break;
    }
    case sim::FloorPatch::Kind::HalfPlane: {
        // normal . p >= offset: a large square on that side.
        const sim::Vec2 n = patch.normal();
        const sim::Vec2 foot = n * patch.offset();
        const sim::Vec2 along{-n.y, n.x};
        const double big = 10.0;
        QPolygonF poly;
        poly << toScene(foot + along * big) << toScene(foot + along * big + n * big)
             << toScene(foot - along * big + n * big) << toScene(foot - along * big);
        path.addPolygon(poly);
        path.closeSubpath();
        break;
    }
    }
    return path;
}

} // namespace dtf::ui
