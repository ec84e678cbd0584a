// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <ctime>
#include <string>

namespace dtf::core {

/// A note as irace prints one, stamped with the time `when` in UTC: "# 2026-12-17 08:00:00 UTC: text".
std::string iraceNote(const std::string& text, std::time_t when);
/// The same, stamped now.
std::string iraceNote(const std::string& text);

} // namespace dtf::core
