// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "base/ParallelFor.h"
#include "bench/scaling/DesignTrace.h"
#include "core/evaluation/SimulationPool.h"

#include <chrono>

namespace dtf::bench {

/// A pool that runs what a design asks of it on threads of this process, as the local pool does, and
/// writes down the design's shape (DesignTrace): every batch, the gap before it and each simulation's
/// wall time. Each job goes to the inner pool alone, from a thread of its own, so that its time is its own.
class RecordingPool final : public core::SimulationPool {
public:
    explicit RecordingPool(int threads) : inner_(threads), threads_(inner_.threads()), last_(now()) {}

    int addMission(const core::Mission& mission) override { return inner_.addMission(mission); }
    std::vector<core::RunFeatures> run(const std::vector<core::SimulationJob>& jobs,
                                       std::stop_token stop = {}) override {
        DesignTrace::Batch b;
        b.gap = now() - last_;
        b.jobs.resize(jobs.size());
        std::vector<core::RunFeatures> out(jobs.size());
        base::parallelFor(jobs.size(), threads_, [&](std::size_t i) {
            const double t0 = now();
            out[i] = inner_.run({jobs[i]}, stop)[0];
            b.jobs[i] = static_cast<float>(now() - t0);
        });
        trace_.batches.push_back(std::move(b));
        last_ = now();
        return out;
    }
    std::string describe() const override { return inner_.describe(); }
    int slotCount() const override { return threads_; }

    /// The trace so far, with the time since the last batch as its tail; the next one begins now.
    DesignTrace cut(const std::string& name) {
        DesignTrace t = std::move(trace_);
        trace_ = {};
        t.name = name;
        t.tail = now() - last_;
        last_ = now();
        return t;
    }

private:
    static double now() {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    }
    core::LocalSimulationPool inner_;
    int threads_;
    double last_;
    DesignTrace trace_;
};

} // namespace dtf::bench
