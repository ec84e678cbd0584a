// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/mission/MissionIdentity.h"

#include "core/mission/MissionFile.h"

#include <cstdint>
#include <cstdio>

namespace dtf::core {

std::string missionIdentity(const Mission& mission) {
    nlohmann::json j = MissionFile::toJson(mission);
    j.erase("generator");
    const std::string text = j.dump();
    std::uint64_t h = 0xcbf29ce484222325ULL; // FNV-1a, 64 bits
    for (const unsigned char c : text) {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return hex;
}

} // namespace dtf::core
