// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"
#include "core/mission/Mission.h"

#include <string>

namespace dtf::core {

/// Where the hand-made machines of a mission file are: baseline/ beside it (missions/AB.json ->
/// missions/baseline/).
std::string defaultBaselineFolder(const std::string& missionPath);

/// The manual baseline of a mission: the machine folder/<label>.json of each sub-mission, the two of a
/// composite mission joined by the switch. Throws ControllerFileError naming the file and problem.
ControllerDescription manualBaseline(const Mission& mission, const std::string& folder);

} // namespace dtf::core
