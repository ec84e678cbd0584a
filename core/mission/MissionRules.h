// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/Mission.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace dtf::core {

/// What a part of a mission breaks of the rules every mission keeps, in the words that both the mission
/// file's reader (so `dtf mission check`) and the editor use: the field of the part it is about ("end",
/// "label"; empty for the part as a whole) and the problem ("must be later than 0").
struct RuleBreach {
    std::string field;
    std::string problem;
};

/// The least area of a floor patch or start region, square metres (1 cm²): below it a patch marks nothing.
inline constexpr double kMinimumPatchArea = 1e-4;

/// A floor patch, or a start region, of `arena`: it lies inside the arena as drawn (the walls' centre line,
/// to a micrometre), has an area of at least kMinimumPatchArea, and, as a polygon, has no two vertices on
/// one point and no edges that cross. A half-plane must cover some of the arena.
std::optional<RuleBreach> patchBreach(const sim::Arena& arena, const sim::FloorPatch& patch);

/// A start in `arena`: a region is a patch that patchBreach accepts and that holds the mission's robots
/// (a trial draw with a fixed seed, as StartDistribution::draw places them); fixed poses are
/// Mission::kRobots bodies inside the arena, none overlapping another. Field "region" or "poses".
std::optional<RuleBreach> startBreach(const sim::Arena& arena, const sim::StartDistribution& start);

/// Sub-mission k of `mission`, against the sub-missions before it and the mission's duration: a label that
/// no other sub-mission has, an end after the one before it, not after the mission's end, on a 100-ms
/// control step, and at least one demonstration.
std::optional<RuleBreach> subMissionBreach(const Mission& mission, std::size_t k);

/// The first breach of any sub-mission, with its index.
std::optional<std::pair<std::size_t, RuleBreach>> subMissionsBreach(const Mission& mission);

/// How messages name patch i of a floor: "patch 3 (grey stripe)", or "patch 3" without a name.
std::string patchTitle(const std::vector<sim::FloorPatch>& floor, std::size_t i);

/// The area of a patch, square metres (a half-plane's is infinite).
double patchArea(const sim::FloorPatch& patch);

} // namespace dtf::core
