// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/arena/FloorGrid.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace dtf::sim {

namespace {
enum class Cover { Inside, Outside, Unknown };

/// Whether the square [lo, lo + size]^2 lies wholly inside or wholly outside the patch; Unknown when a
/// boundary may cross it (conservative: Unknown is always safe).
Cover cover(const FloorPatch& patch, Vec2 lo, double size) {
    const Vec2 corners[4] = {lo, lo + Vec2{size, 0}, lo + Vec2{0, size}, lo + Vec2{size, size}};
    switch (patch.kind()) {
    case FloorPatch::Kind::Disc: {
        const Vec2 c = patch.centre();
        double far2 = 0.0;
        for (const Vec2& k : corners) {
            far2 = std::max(far2, (k - c).squaredLength());
        }
        const Vec2 nearest{std::clamp(c.x, lo.x, lo.x + size), std::clamp(c.y, lo.y, lo.y + size)};
        const double r2 = patch.radius() * patch.radius();
        if (far2 < r2) {
            return Cover::Inside;
        }
        return (nearest - c).squaredLength() > r2 ? Cover::Outside : Cover::Unknown;
    }
    case FloorPatch::Kind::HalfPlane:
    case FloorPatch::Kind::Polygon: {
        // Inside when all corners are (the patches that reach here are convex or half-planes, whose
        // inside is convex); outside when the patch's distance from the centre exceeds the half-diagonal.
        bool all = true;
        for (const Vec2& k : corners) {
            all = all && patch.contains(k);
        }
        if (all && (patch.kind() == FloorPatch::Kind::HalfPlane || patch.isConvex())) {
            return Cover::Inside;
        }
        const Vec2 centre = lo + Vec2{0.5 * size, 0.5 * size};
        return patch.distance(centre) > 0.5 * size * std::sqrt(2.0) * 1.0000001 ? Cover::Outside
                                                                                : Cover::Unknown;
    }
    }
    return Cover::Unknown;
}
} // namespace

FloorGrid::FloorGrid(const std::vector<FloorPatch>& patches, double backgroundGrey, Vec2 lower, Vec2 upper) {
    origin_ = lower - Vec2{kCellSize, kCellSize};
    columns_ = static_cast<std::size_t>(std::ceil((upper.x - origin_.x) / kCellSize)) + 1;
    rows_ = static_cast<std::size_t>(std::ceil((upper.y - origin_.y) / kCellSize)) + 1;
    std::vector<double> greys(columns_ * rows_, -1.0);
    for (std::size_t iy = 0; iy < rows_; ++iy) {
        for (std::size_t ix = 0; ix < columns_; ++ix) {
            const Vec2 lo =
                origin_ + Vec2{static_cast<double>(ix) * kCellSize, static_cast<double>(iy) * kCellSize};
            // The last patch that covers the cell wholly decides, unless a later one may cross it.
            double grey = backgroundGrey;
            bool known = true;
            for (const FloorPatch& p : patches) {
                const Cover c = cover(p, lo, kCellSize);
                if (c == Cover::Inside) {
                    grey = p.grey();
                    known = true;
                } else if (c == Cover::Unknown) {
                    known = false;
                }
            }
            greys[iy * columns_ + ix] = known ? grey : -1.0;
        }
    }
    greys_ = std::make_shared<const std::vector<double>>(std::move(greys));
}

} // namespace dtf::sim
