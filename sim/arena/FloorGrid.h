// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/FloorPatch.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace dtf::sim {

/// A cache over the floor patches that answers "which grey is the floor here" with one lookup for most
/// points: the floor is cut into square cells, and a cell that no patch boundary crosses stores its grey.
/// Cells that a boundary crosses are marked mixed, and the patches themselves answer there, so the
/// result is always exactly what the patches say.
class FloorGrid {
public:
    static constexpr double kCellSize = 0.02;

    FloorGrid() = default;
    FloorGrid(const std::vector<FloorPatch>& patches, double backgroundGrey, Vec2 lower, Vec2 upper);

    /// The grey of a uniform cell, or a negative value where the patches must be asked.
    double lookup(Vec2 p) const {
        const double fx = (p.x - origin_.x) * inverseCell_;
        const double fy = (p.y - origin_.y) * inverseCell_;
        if (fx < 0.0 || fy < 0.0) {
            return -1.0;
        }
        const auto ix = static_cast<std::size_t>(fx);
        const auto iy = static_cast<std::size_t>(fy);
        if (ix >= columns_ || iy >= rows_) {
            return -1.0;
        }
        return (*greys_)[iy * columns_ + ix];
    }

private:
    Vec2 origin_;
    double inverseCell_ = 1.0 / kCellSize;
    std::size_t columns_ = 0;
    std::size_t rows_ = 0;
    // -1 for mixed cells. Shared by the copies (it never changes once built): every simulation copies its
    // arena, and the grid of a 100-robot arena is 350 KB.
    // (Null for an empty grid: lookup() never reaches it with no columns.)
    std::shared_ptr<const std::vector<double>> greys_;
};

} // namespace dtf::sim
