// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

namespace dtf::base {

/// A length of time as the progress lines show it, on the command line and in the desktop program alike:
/// "1 h 02 min", "3 min 05 s", "12 s".
std::string formatDuration(double seconds);

} // namespace dtf::base
