// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <nlohmann/json.hpp>

#include <cstddef>

namespace dtf::ui {

/// The text the run panel shows for a run folder: its settings, and either the fresh-seed score with the
/// controller each loop kept, or how far an unfinished run got. `settings` and `result` are the folder's
/// settings.json and result.json, null when missing; `iterations` the iterations written so far.
QString runSummary(const QString& folder, const nlohmann::json& settings, const nlohmann::json& result,
                   std::size_t iterations);

} // namespace dtf::ui
