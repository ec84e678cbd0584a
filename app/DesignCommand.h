// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace dtf::app {

/// Adds `dtf design --mission FILE --method mo|2so|mo-rank|manual --out DIR` and `dtf design --resume DIR`.
std::function<int()> addDesignCommand(CLI::App& dtf);

} // namespace dtf::app
