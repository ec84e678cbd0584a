// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/robot/Epuck.h"

#include <span>
#include <vector>

namespace dtf::sim {

/// Finds, for every robot, the other robots within a reach: a uniform grid of reach-sized cells over a
/// bounding box, so each robot looks at the 3 x 3 cells around its own and the work grows with the number
/// of robots in reach, not with the square of the swarm (for fewer than kMinimumRobots: all pairs).
///
/// Each list comes out in robot index order, exactly as an all-pairs loop over i < j would build it, so
/// sensors that draw random numbers per neighbour stay bit-identical whatever the grid.
class NeighbourGrid {
public:
    NeighbourGrid(Vec2 lower, Vec2 upper, double reach);

    /// Fills lists[i] with every robot j != i within the reach of robot i (offset from i to j).
    void find(std::span<const RobotBody> robots, std::vector<std::vector<Neighbour>>& lists);

private:
    /// A flat loop over all pairs is faster for the swarms of the experiments: its one branch is nearly
    /// always "out of reach" and predicted, while the grid's scan of the 3 x 3 cells mispredicts about
    /// every other test. Measured with the positions of random-walk runs at the paper's density (ns per
    /// robot, grid against all pairs): 20 robots 12.5 / 11.3, 100 robots 102 / 43, 300 robots 135 / 133,
    /// 1,000 robots 169 / 361. So the grid is used from 300 robots on, and only when the arena is at least
    /// 5 x 5 cells (in a smaller one the 3 x 3 cells around a robot cover most of it anyway).
    static constexpr int kMinimumRobots = 300;
    static constexpr int kMinimumCells = 25;

    void findAllPairs(std::span<const RobotBody> robots, std::vector<std::vector<Neighbour>>& lists) const;
    int cellOf(Vec2 p) const;

    Vec2 lower_;
    double reach_;
    double inverseCell_;
    int columns_;
    int rows_;
    std::vector<int> cellStart_; // counting sort of robots by cell: cellStart_[c] .. cellStart_[c + 1]
    struct Entry {
        Vec2 position;
        int index;
    };
    std::vector<Entry> sorted_; // robots by cell, ascending index within a cell
    std::vector<int> cellOfRobot_;
    std::vector<int> next_; // next free slot per cell while sorting
};

} // namespace dtf::sim
