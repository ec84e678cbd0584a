// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/SlotReport.h"

#include "base/Duration.h"

#include <cstdio>

namespace dtf::app {

std::string slotReport(const core::SlotUsage& usage, double cpuSeconds, double wallSeconds) {
    char text[160];
    std::snprintf(text, sizeof text, "# slots busy %.1f %% of %d slot%s x %s; CPU / wall %.2f",
                  100.0 * usage.busyShare(), usage.slotCount, usage.slotCount == 1 ? "" : "s",
                  base::formatDuration(usage.wallSeconds).c_str(),
                  wallSeconds > 0.0 ? cpuSeconds / wallSeconds : 0.0);
    return text;
}

} // namespace dtf::app
