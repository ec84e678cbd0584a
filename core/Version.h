// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string_view>

namespace dtf::core {

/// The program's version (the project's), written into every file we produce.
std::string_view programVersion();
/// The git commit the program was built from ("<hash>", "<hash>-dirty" when tracked files differed from
/// it, "unknown" outside a checkout): a run folder records it, so a result can be traced to its code.
std::string_view programCommit();

} // namespace dtf::core
