// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace dtf::app {

/// Adds `dtf fsm explain|random|parameters`; the returned function runs the chosen one once parsed.
std::function<int()> addFsmCommand(CLI::App& dtf);

/// An FSM string is one argument that itself starts with "--" ("--nstates 2 --s0 ..."), which a
/// command-line parser would take for an option. Rewrites `--fsm "<string>"` and a bare "<string>" into
/// `--fsm=<string>`, which every parser reads as one value.
std::vector<std::string> protectFsmArguments(int argc, char** argv);

} // namespace dtf::app
