// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the mission reader. Any input must either give a mission that writes and reads back the
// same, or be refused with a MissionFileError whose message names the file; anything else aborts.
#include "core/mission/MissionFile.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const dtf::core::Mission m = dtf::core::MissionFile::parse(text, "fuzz.json");
        const std::string again = dtf::core::MissionFile::toJson(m).dump();
        const dtf::core::Mission back = dtf::core::MissionFile::parse(again, "fuzz.json");
        if (dtf::core::MissionFile::toJson(back).dump() != again) {
            std::fprintf(stderr, "a mission did not read back as written\n");
            std::abort();
        }
        (void)dtf::core::MissionFile::warnings(m);
    } catch (const dtf::core::MissionFileError& e) {
        const std::string message = e.what();
        if (message.rfind("fuzz.json: ", 0) != 0 || message.size() <= 11) {
            std::fprintf(stderr, "refused without a proper message: %s\n", message.c_str());
            std::abort();
        }
    }
    return 0;
}
