// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/FloorPatch.h"

#include <QPainterPath>

namespace dtf::ui {

/// The outline of a floor patch (or start region) in scene coordinates (ui/arena/ArenaItem.h, toScene); a
/// half-plane as a large square on its side, for drawing clipped to the arena.
QPainterPath patchPath(const sim::FloorPatch& patch);

} // namespace dtf::ui
