// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/CpuTime.h"
#include "core/evaluation/SlotUsage.h"

#include <string>

namespace dtf::app {

using base::processCpuSeconds;

/// The closing line of a run on how busy it kept the machine: the share of the pool's slot time spent
/// simulating (measured in the process), and CPU over wall time of this process (the OS's count):
/// "# slots busy 97.1 % of 2 slots x 5m 12s; CPU / wall 1.95".
std::string slotReport(const core::SlotUsage& usage, double cpuSeconds, double wallSeconds);

} // namespace dtf::app
