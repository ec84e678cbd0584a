// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace dtf::app {

/// Adds `dtf tune --scenario FILE`: Iterated F-race on an irace scenario with its external target runner.
std::function<int()> addTuneCommand(CLI::App& dtf);

} // namespace dtf::app
