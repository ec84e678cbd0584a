// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace dtf::app {

/// Adds `dtf experiment --protocol paper|quick|smoke [--missions AB,BA,...] [--designs N] --out DIR`.
std::function<int()> addExperimentCommand(CLI::App& dtf);

} // namespace dtf::app
