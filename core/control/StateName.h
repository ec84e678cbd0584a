// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

namespace dtf::core {

/// Which machine of a controller a state is in: the only one, or the first (A) or second (B) of a switched
/// controller.
enum class MachineRole { Only, First, Second };

/// The one name of a state wherever one is shown (the diagram's boxes, the replay's robots): "s1" in a
/// single machine, "A:s1" and "B:s1" in the first and second machine of a switched controller. Each
/// machine counts its states from 0, as its diagram and its AutoMoDe string do.
std::string stateName(MachineRole role, int index);

/// The name of a state as a recording holds it: a switched controller records its second machine's
/// states after the first's (sim::SwitchedController::kSecondStateOffset and up), so such an index is
/// "B:s<index - offset>" whatever `switched` says; below it, "A:s<index>" when `switched`, else "s<index>".
std::string recordedStateName(int recorded, bool switched);

} // namespace dtf::core
