// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/control/StateName.h"

#include "sim/control/SwitchedController.h"

namespace dtf::core {

std::string stateName(MachineRole role, int index) {
    // Appended piece by piece: GCC 12 at -O3 sees a false overlap in "A:" + ("s" + number) (-Wrestrict).
    std::string out;
    if (role == MachineRole::First) {
        out = "A:";
    } else if (role == MachineRole::Second) {
        out = "B:";
    }
    out += 's';
    out += std::to_string(index);
    return out;
}

std::string recordedStateName(int recorded, bool switched) {
    constexpr int kOffset = sim::SwitchedController::kSecondStateOffset;
    if (recorded >= kOffset) {
        return stateName(MachineRole::Second, recorded - kOffset);
    }
    return stateName(switched ? MachineRole::First : MachineRole::Only, recorded);
}

} // namespace dtf::core
