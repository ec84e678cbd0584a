// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Arena.h"

#include <cstddef>
#include <functional>
#include <string>

namespace dtf::core {

/// What the editor's handles do to a floor patch (or a start region), without Qt: each returns the patch
/// changed in one way, its name and grey kept. Geometry that cannot be (a rectangle of no width, a polygon
/// of two vertices) throws std::invalid_argument with the reason, as FloorPatch's constructors do.

/// The patch moved by `delta` metres (a half-plane along its normal).
sim::FloorPatch movedPatch(const sim::FloorPatch& patch, sim::Vec2 delta);
/// A disc with radius `radius` (metres).
sim::FloorPatch withRadius(const sim::FloorPatch& disc, double radius);
/// A rectangle's corner `corner` (0..3, in the order of FloorPatch::rectangle) moved to `to` while the
/// opposite corner stays: the size follows, the angle is kept.
sim::FloorPatch withCorner(const sim::FloorPatch& rectangle, std::size_t corner, sim::Vec2 to);
/// A rectangle turned to `angle` (radians) about its centre.
sim::FloorPatch withAngle(const sim::FloorPatch& rectangle, double angle);
/// A polygon with vertex i at `to`; with a new vertex after vertex i; without vertex i.
sim::FloorPatch withVertex(const sim::FloorPatch& polygon, std::size_t i, sim::Vec2 to);
sim::FloorPatch withVertexAfter(const sim::FloorPatch& polygon, std::size_t i, sim::Vec2 at);
sim::FloorPatch withoutVertex(const sim::FloorPatch& polygon, std::size_t i);

/// An edit taken as far as the rules allow (core/mission/MissionRules.h, patchBreach): `edit(1)` when it is
/// allowed; else the largest allowed step t of 63/64, 62/64, ..., pushed by bisection towards the first
/// refused step (t = 0 is the patch as it was, taken to be allowed), and why it stopped short, so that a
/// patch dragged into a wall stops at the wall.
struct PatchEdit {
    sim::FloorPatch patch;
    std::string reason; ///< empty when edit(1) was allowed
};
PatchEdit farthestAllowed(const sim::Arena& arena, const sim::FloorPatch& before,
                          const std::function<sim::FloorPatch(double t)>& edit);

} // namespace dtf::core
