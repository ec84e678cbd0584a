// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace dtf::app {

/// `dtf figures --results DIR --out FOLDER [--format pdf,svg,png] [--png-size WxH]`: hands its arguments to
/// the dtf-figures program beside dtf (which draws with Qt, offscreen), so that dtf itself links no Qt.
std::function<int()> addFiguresCommand(CLI::App& app, int argc, char** argv);

} // namespace dtf::app
