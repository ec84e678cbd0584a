// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace dtf::app {

/// Adds `dtf simulate` to the command line; the returned function runs it once parsed and gives the exit
/// status.
std::function<int()> addSimulateCommand(CLI::App& dtf);

} // namespace dtf::app
