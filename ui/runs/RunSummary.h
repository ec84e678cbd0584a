// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/RunFolder.h"

#include <QString>

namespace dtf::ui {

/// The text the run panel shows for a run folder: its settings and the mission it ran, and either the
/// fresh-seed score with its seeds and the machine each loop kept, or how far an unfinished run got. A run
/// still being written (or a broken file) shows what can be read, and says what cannot.
QString runSummary(const core::RunFolder& folder);

} // namespace dtf::ui
