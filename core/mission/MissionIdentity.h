// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/Mission.h"

#include <string>

namespace dtf::core {

/// What a mission is, by content, not by name: 16 hex digits of a 64-bit FNV-1a hash of the mission as its
/// file holds it (MissionFile::toJson, without the "generator" line, so the program's version does not
/// count; key order and number formatting are the writer's, so the layout of the file read does not
/// count either). Two runs of one identity ran the same arena, start, length and demonstrations; an edited
/// copy of "EA" is another mission, however it is named.
std::string missionIdentity(const Mission& mission);

} // namespace dtf::core
