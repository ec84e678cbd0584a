// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace dtf::app {

/// `dtf report FOLDER...`: the tables of the finished designs under any folders (experiments, their
/// archives, the desktop program's runs) in one, running and writing nothing.
std::function<int()> addReportCommand(CLI::App& dtf);

} // namespace dtf::app
