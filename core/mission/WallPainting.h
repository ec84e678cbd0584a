// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/WallSchedule.h"

#include <vector>

namespace dtf::core {

/// What the editor does to a mission's wall schedule (a list of "from time t on, block b is colour c"
/// events, sim/arena/WallSchedule.h), without Qt.

using WallEvents = std::vector<sim::WallSchedule::Event>;

/// The distinct times at which any block changes colour, in order.
std::vector<double> wallChangeTimes(const WallEvents& events);

/// The same colours at every time in the fewest events: at each change, either the blocks that change, or
/// every block in the most common colour and then the others, whichever is shorter (the paper's schedules
/// are written the second way). Times with no change drop out.
WallEvents tidiedWalls(const WallEvents& events, int blockCount);

/// The schedule with `blocks` (indices of the arena's `blockCount` blocks) showing `colour` from `from`
/// seconds to the end of the run: their own events from `from` on are dropped (one for every block becomes
/// one for each block not painted), and the new ones follow the events up to `from`, so the schedule stays
/// in time order; the result is tidied (tidiedWalls).
WallEvents paintedWalls(const WallEvents& events, const std::vector<int>& blocks, double from,
                        sim::Colour colour, int blockCount);

/// Every event at `from` seconds moved to `to` (a change, such as the cue, dragged along the timeline),
/// the list kept in time order.
WallEvents movedWallChange(const WallEvents& events, double from, double to);

/// The colour of each of `blockCount` blocks at `seconds`.
std::vector<sim::Colour> wallColoursAt(const WallEvents& events, double seconds, int blockCount);

} // namespace dtf::core
