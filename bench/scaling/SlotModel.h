// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bench/scaling/DesignTrace.h"

#include <vector>

namespace dtf::bench {

/// A discrete-event model of designs run side by side on N simulation slots, scheduled as DesignScheduler
/// and the pools schedule them: the designs open in order, at most `maxOpen` at once (0: slots + 1); each
/// design waits its gap, puts its batch in, and waits for all of it; a free slot takes the next job of the
/// open design of the lowest place. A design's gaps take no slot (its own thread; on a cluster rank 0's
/// core). `jobOverhead` seconds are added to every job (an MPI worker's messages and (de)serialisation),
/// and under MPI every job takes `dispatchSeconds` of rank 0's one dispatcher thread first: a throughput
/// bound (its sends run ahead of the slots, two chunks per rank, so only a busy dispatcher delays a job).
struct SlotModel {
    int slots = 1;
    int maxOpen = 0;
    double jobOverhead = 0.0;
    double dispatchSeconds = 0.0;

    struct Outcome {
        double wallSeconds = 0.0;
        double busySeconds = 0.0;       ///< slot-seconds simulating (the overhead not counted)
        double dispatcherSeconds = 0.0; ///< rank 0's dispatcher busy
        double efficiency(int slots) const {
            return wallSeconds > 0.0 ? busySeconds / (slots * wallSeconds) : 0.0;
        }
    };
    /// The designs in order; each pointer may appear several times (designs of the same shape).
    Outcome run(const std::vector<const DesignTrace*>& designs) const;
};

} // namespace dtf::bench
