// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace dtf::app {

/// Adds `dtf mission check|features`; the returned function runs the chosen one once parsed.
std::function<int()> addMissionCommand(CLI::App& dtf);

/// Adds `dtf evaluate`.
std::function<int()> addEvaluateCommand(CLI::App& dtf);

} // namespace dtf::app
