// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

#ifndef DTF_MISSIONS_DIR
#error "DTF_MISSIONS_DIR must name the shipped missions folder"
#endif

namespace dtf::test {

/// The path of a shipped mission file: missions/<name>.json.
inline std::string shipped(const std::string& name) {
    return std::string(DTF_MISSIONS_DIR) + "/" + name + ".json";
}

} // namespace dtf::test
