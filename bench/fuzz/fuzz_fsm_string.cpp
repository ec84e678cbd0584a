// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the AutoMoDe FSM string parser. Any input must either give a valid machine whose
// canonical string reads back to the same machine, or be refused with an FsmStringError that says why.
#include "core/control/FsmString.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const dtf::sim::StateMachine m = dtf::core::parseFsmString(text);
        if (!m.problem().empty() || dtf::core::parseFsmString(dtf::core::formatFsmString(m)) != m) {
            std::fprintf(stderr, "accepted a machine that does not round-trip: %s\n", text.c_str());
            std::abort();
        }
    } catch (const dtf::core::FsmStringError& e) {
        const std::string message = e.what();
        if (message.rfind("FSM string: ", 0) != 0 || message.size() <= 12) {
            std::fprintf(stderr, "refused without a proper message: %s\n", message.c_str());
            std::abort();
        }
    }
    return 0;
}
