// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/RandomGenerator.h"
#include "sim/arena/Arena.h"
#include "sim/robot/Epuck.h"

#include <string>
#include <vector>

namespace dtf::core {

/// Where a demonstration's robots may stand, as an editor enforces it: each body wholly inside the arena,
/// and no two bodies overlapping. (Mission files accept more, because the public demonstrations were
/// placed by hand with overlaps; see MissionFile::warnings.)
struct PlacementRules {
    double wallClearance = sim::epuck::kBodyRadius;      ///< centre to every wall, at least
    double robotSpacing = 2.0 * sim::epuck::kBodyRadius; ///< centre to centre, at least
};

/// Where a dropped robot lands, and why not where it was dropped (empty when it is there).
struct Placement {
    sim::Vec2 position;
    std::string reason;
};

/// Robot `index` of `robots` dropped at `wanted`: there when the rules allow it; else the allowed place
/// nearest to it (pushed off the walls and the other robots), or, when none is found near, the farthest
/// allowed point on the way from where the robot was. `robots[index]` is taken to be allowed.
Placement placeRobot(const sim::Arena& arena, const std::vector<sim::Vec2>& robots, int index,
                     sim::Vec2 wanted, const PlacementRules& rules = {});

/// The robots `moving` (indices) of `robots` moved together by `delta`: by the largest part of delta (in
/// steps of 1/64) that keeps every moved robot allowed, so a group drag stops as a whole at the first
/// wall or robot it meets. Returns the new positions of all robots and, when stopped short, why.
struct GroupMove {
    std::vector<sim::Vec2> robots;
    std::string reason;
};
GroupMove moveRobots(const sim::Arena& arena, const std::vector<sim::Vec2>& robots,
                     const std::vector<int>& moving, sim::Vec2 delta, const PlacementRules& rules = {});

/// Empty when every robot is where the rules allow; else the first problem ("robot 4 overlaps robot 9").
std::string placementProblem(const sim::Arena& arena, const std::vector<sim::Vec2>& robots,
                             const PlacementRules& rules = {});

/// `count` robots in a tidy block at the centre, 10 cm apart: rows of 5 from the top left, numbered row by
/// row (a new demonstration, to drag from).
std::vector<sim::Vec2> centredGrid(int count);

/// Mirror images: left-right (x -> -x) and up-down (y -> -y). The paper's hexagon is symmetric under both,
/// so allowed robots stay allowed; the floor patches swap sides (left and right triangle).
enum class MirrorAxis { LeftRight, UpDown };
std::vector<sim::Vec2> mirrored(const std::vector<sim::Vec2>& robots, MirrorAxis axis);

/// A region drawn by the user: a disc or a polygon (vertices in order, either direction).
struct Region {
    std::vector<sim::Vec2> polygon; ///< empty for a disc
    sim::Vec2 centre;
    double radius = 0.0;
    bool contains(sim::Vec2 p) const;
};

/// `count` robots at uniformly random allowed places inside `region` (rejection sampling). Throws
/// std::invalid_argument naming the region when it cannot hold them (after many tries).
std::vector<sim::Vec2> scattered(const sim::Arena& arena, const Region& region, int count,
                                 base::RandomGenerator& rng, const PlacementRules& rules = {});

} // namespace dtf::core
