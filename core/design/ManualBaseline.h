// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"
#include "core/mission/Mission.h"

#include <string>

namespace dtf::core {

/// Where the hand-made machines of a mission are: baseline/ beside its file (missions/AB.json ->
/// missions/baseline/) when that holds a machine for each of its sub-missions' labels, else the bundled
/// baseline (the program's missions/baseline/) when that does, so a mission saved anywhere (a copy, an
/// edited mission) still has the paper's machines for A to E. Throws ControllerFileError naming the
/// places looked in when neither holds them all. missionPath may be empty (a mission not saved yet).
std::string baselineFolderFor(const Mission& mission, const std::string& missionPath);
/// Why the manual baseline cannot play `mission` (saved at `missionPath`, which may be empty), in the words
/// that `dtf design --method manual` refuses it with and the desktop program disables the method with; empty
/// when baselineFolderFor finds its machines.
std::string manualBaselineProblem(const Mission& mission, const std::string& missionPath);
/// The bundled baseline folder.
std::string bundledBaselineFolder();

/// The manual baseline of a mission: the machine folder/<label>.json of each sub-mission, the two of a
/// composite mission joined by the switch. Throws ControllerFileError naming the file and problem.
ControllerDescription manualBaseline(const Mission& mission, const std::string& folder);

} // namespace dtf::core
