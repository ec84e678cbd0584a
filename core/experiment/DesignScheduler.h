// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/evaluation/SimulationPool.h"

#include <functional>
#include <stop_token>
#include <vector>

namespace dtf::core {

/// Runs the designs of an experiment side by side over one pool, so that whenever one waits (at the end
/// of a race step, for its learning step, for its score) the others' simulations fill the free slots.
/// Each design runs on a thread of its own and sees the pool through a RankedPool of its place in the
/// list: the first designs take the slots first and finish first, the later ones fill what is left. A
/// design's result does not depend on the others (its seeds are its own, and a pool returns a batch's
/// results in job order), so it is the same, bit for bit, as when it runs alone.
class DesignScheduler {
public:
    /// One design: runs (or continues) it on `pool` until done (true) or until `stop` stops it (false;
    /// it checkpoints first, as a design does).
    using Task = std::function<bool(SimulationPool& pool, std::stop_token stop)>;

    /// At most `maxOpen` designs at once; 0: defaultOpen(pool).
    DesignScheduler(SimulationPool& pool, int maxOpen = 0);

    /// The designs open at once by default: one more than the pool has slots, so that every slot can
    /// have a design with work for it even when each offers only one job at a time.
    static int defaultOpen(const SimulationPool& pool);
    int maxOpen() const { return maxOpen_; }

    /// Runs every task, in order, at most maxOpen() at once. True when all finished; false when `stop`
    /// stopped them. When a task throws, the others are stopped (they checkpoint), and the first error
    /// is rethrown once all have returned. `finished` is called after each task that finished, with its
    /// place, one call at a time.
    bool run(const std::vector<Task>& tasks, std::stop_token stop,
             const std::function<void(std::size_t)>& finished = {});

private:
    SimulationPool& pool_;
    int maxOpen_;
};

} // namespace dtf::core
