// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace dtf::core {

/// How busy a pool's simulation slots (its threads, or its worker ranks' threads) have been since the pool
/// was made: the slot-seconds it offered and the slot-seconds spent simulating. Two readings give the share
/// of the time between them (since()).
struct SlotUsage {
    int slotCount = 0;
    double wallSeconds = 0.0; ///< since the pool was made
    double busySeconds = 0.0; ///< slot-seconds spent simulating

    double slotSeconds() const { return slotCount * wallSeconds; }
    /// Busy slot-seconds over offered slot-seconds, 0 when none were offered.
    double busyShare() const { return slotSeconds() > 0.0 ? busySeconds / slotSeconds() : 0.0; }
    /// What happened between `earlier` and this reading, of the same pool.
    SlotUsage since(const SlotUsage& earlier) const {
        return {slotCount, wallSeconds - earlier.wallSeconds, busySeconds - earlier.busySeconds};
    }
};

} // namespace dtf::core
