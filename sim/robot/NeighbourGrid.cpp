// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/robot/NeighbourGrid.h"

#include <algorithm>
#include <cmath>

namespace dtf::sim {

NeighbourGrid::NeighbourGrid(Vec2 lower, Vec2 upper, double reach)
    : lower_(lower), reach_(reach), inverseCell_(1.0 / reach) {
    columns_ = std::max(1, static_cast<int>(std::ceil((upper.x - lower.x) * inverseCell_)));
    rows_ = std::max(1, static_cast<int>(std::ceil((upper.y - lower.y) * inverseCell_)));
    cellStart_.assign(static_cast<std::size_t>(columns_ * rows_ + 1), 0);
}

void NeighbourGrid::findAllPairs(std::span<const RobotBody> robots,
                                 std::vector<std::vector<Neighbour>>& lists) const {
    for (auto& list : lists) {
        list.clear();
    }
    const std::size_t n = robots.size();
    const double reach2 = reach_ * reach_;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 pi = robots[i].position;
        for (std::size_t j = i + 1; j < n; ++j) {
            const Vec2 d = robots[j].position - pi;
            const double d2 = d.squaredLength();
            if (d2 <= reach2) {
                const double dist = std::sqrt(d2);
                lists[i].push_back({static_cast<int>(j), d, dist});
                lists[j].push_back({static_cast<int>(i), -d, dist});
            }
        }
    }
}

int NeighbourGrid::cellOf(Vec2 p) const {
    // Clamped: a robot a hair outside the box still lands in a border cell and is still compared.
    const int cx = std::clamp(static_cast<int>((p.x - lower_.x) * inverseCell_), 0, columns_ - 1);
    const int cy = std::clamp(static_cast<int>((p.y - lower_.y) * inverseCell_), 0, rows_ - 1);
    return cy * columns_ + cx;
}

void NeighbourGrid::find(std::span<const RobotBody> robots, std::vector<std::vector<Neighbour>>& lists) {
    if (static_cast<int>(robots.size()) < kMinimumRobots || columns_ * rows_ < kMinimumCells) {
        findAllPairs(robots, lists);
        return;
    }
    const int n = static_cast<int>(robots.size());
    cellOfRobot_.resize(static_cast<std::size_t>(n));
    sorted_.resize(static_cast<std::size_t>(n));
    std::fill(cellStart_.begin(), cellStart_.end(), 0);
    for (int i = 0; i < n; ++i) {
        const int c = cellOf(robots[static_cast<std::size_t>(i)].position);
        cellOfRobot_[static_cast<std::size_t>(i)] = c;
        ++cellStart_[static_cast<std::size_t>(c) + 1];
    }
    for (std::size_t c = 1; c < cellStart_.size(); ++c) {
        cellStart_[c] += cellStart_[c - 1];
    }
    next_.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (int i = 0; i < n; ++i) {
        const auto c = static_cast<std::size_t>(cellOfRobot_[static_cast<std::size_t>(i)]);
        const auto k = static_cast<std::size_t>(next_[c]++);
        sorted_[k] = {robots[static_cast<std::size_t>(i)].position, i};
    }
    for (auto& list : lists) {
        list.clear();
    }
    const double reach2 = reach_ * reach_;
    for (int i = 0; i < n; ++i) {
        const Vec2 pi = robots[static_cast<std::size_t>(i)].position;
        const int c = cellOfRobot_[static_cast<std::size_t>(i)];
        const int cx = c % columns_, cy = c / columns_;
        const int x0 = std::max(0, cx - 1), x1 = std::min(columns_ - 1, cx + 1);
        std::vector<Neighbour>& mine = lists[static_cast<std::size_t>(i)];
        // Entries j < i were pushed by the earlier robots, in ascending order; the ones found now come
        // in cell order and are put in order below.
        const std::size_t before = mine.size();
        for (int y = std::max(0, cy - 1); y <= std::min(rows_ - 1, cy + 1); ++y) {
            // Cells are numbered row by row, so the three cells of a row are one run of sorted_.
            const int first = cellStart_[static_cast<std::size_t>(y * columns_ + x0)];
            const int last = cellStart_[static_cast<std::size_t>(y * columns_ + x1 + 1)];
            for (int k = first; k < last; ++k) {
                const Entry& e = sorted_[static_cast<std::size_t>(k)];
                const Vec2 d = e.position - pi;
                const double d2 = d.squaredLength();
                if (d2 <= reach2 && e.index > i) {
                    const double dist = std::sqrt(d2);
                    mine.push_back({e.index, d, dist});
                    lists[static_cast<std::size_t>(e.index)].push_back({i, -d, dist});
                }
            }
        }
        // Insertion sort: the run is short and usually nearly in order.
        for (std::size_t a = before + 1; a < mine.size(); ++a) {
            const Neighbour v = mine[a];
            std::size_t b = a;
            for (; b > before && mine[b - 1].index > v.index; --b) {
                mine[b] = mine[b - 1];
            }
            mine[b] = v;
        }
    }
}

} // namespace dtf::sim
