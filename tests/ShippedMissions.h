// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/MissionFile.h"

#include <string>

#ifndef DTF_MISSIONS_DIR
#error "DTF_MISSIONS_DIR must name the shipped missions folder"
#endif

namespace dtf::test {

/// The path of a shipped mission file: missions/<name>.json.
inline std::string shipped(const std::string& name) {
    return std::string(DTF_MISSIONS_DIR) + "/" + name + ".json";
}

/// Mission DE at a tenth of its length (6 s + 6 s, the walls switching at 6 s): the same design code at a
/// tenth of the cost.
inline core::Mission shortDE() {
    core::Mission m = core::MissionFile::load(shipped("DE"));
    m.duration = 12.0;
    m.subMissions[0].end = 6.0;
    m.subMissions[1].end = 12.0;
    for (auto& e : m.walls) {
        if (e.time > 0.0) {
            e.time = 6.0;
        }
    }
    return m;
}

} // namespace dtf::test
