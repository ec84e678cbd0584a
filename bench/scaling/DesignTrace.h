// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

namespace dtf::bench {

/// What a real design asked of its pool, in order: each batch (a race step, an estimate of mu, the score)
/// with the time the design spent on its own before it (its gap: the race's bookkeeping, a learning step),
/// and each of its simulations' wall time. A design's shape as a pool sees it, for the slot model.
struct DesignTrace {
    struct Batch {
        double gap = 0.0;        ///< seconds since the batch before returned (or since the design began)
        std::vector<float> jobs; ///< each simulation's wall seconds
    };
    std::string name;
    std::vector<Batch> batches;
    double tail = 0.0; ///< seconds from the last batch's return to the design's end

    long long jobCount() const;
    double jobSeconds() const;
    double gapSeconds() const;

    void save(const std::string& path) const;
    /// Throws std::runtime_error naming the file when it is not a trace.
    static DesignTrace load(const std::string& path);
};

} // namespace dtf::bench
