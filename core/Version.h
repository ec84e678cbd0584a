// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string_view>

namespace dtf::core {

/// The program's version ("0.1.0"), written into every file we produce so results can be traced.
std::string_view programVersion();

} // namespace dtf::core
