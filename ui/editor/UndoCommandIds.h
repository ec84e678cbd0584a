// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace dtf::ui {

/// QUndoCommand::id() values of the commands that merge (one list, so two never share an id).
enum UndoCommandId {
    kMoveRobotsCommand = 1,
    kEditFloorCommand = 2,
    kEditWallsCommand = 3,
    kEditStartCommand = 4,
};

} // namespace dtf::ui
