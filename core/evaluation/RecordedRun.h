// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"
#include "core/mission/Mission.h"
#include "sim/Recording.h"

#include <cstdint>

namespace dtf::core {

/// One run of a controller in a mission, recorded step by step for a replay: the very simulation that
/// `dtf simulate --mission M --controller C --seed S` runs (the mission's arena, start and length, the
/// default noise), so a replay shows what the command line prints.
sim::Recording recordRun(const Mission& mission, const ControllerDescription& controller, std::uint64_t seed);

} // namespace dtf::core
