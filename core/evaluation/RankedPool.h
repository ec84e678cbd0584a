// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/evaluation/SimulationPool.h"

namespace dtf::core {

/// One design's view of a pool that several designs share at once: its batches go in at its rank
/// (SimulationPool::runRanked), so that the designs of an experiment take the free slots in their order
/// and the first ones finish first, while the later ones fill what the first leave free.
class RankedPool final : public SimulationPool {
public:
    RankedPool(SimulationPool& shared, int rank) : shared_(shared), rank_(rank) {}

    int addMission(const Mission& mission) override { return shared_.addMission(mission); }
    std::vector<RunFeatures> run(const std::vector<SimulationJob>& jobs, std::stop_token stop = {}) override {
        return shared_.runRanked(jobs, rank_, std::move(stop));
    }
    std::vector<RunFeatures> runRanked(const std::vector<SimulationJob>& jobs, int,
                                       std::stop_token stop) override {
        return run(jobs, std::move(stop));
    }
    std::string describe() const override { return shared_.describe(); }
    int slotCount() const override { return shared_.slotCount(); }
    SlotUsage usage() const override { return shared_.usage(); }
    double cpuSecondsOf(int rank) const override { return shared_.cpuSecondsOf(rank); }
    double ownCpuSeconds() const override { return shared_.cpuSecondsOf(rank_); }
    int rank() const { return rank_; }

private:
    SimulationPool& shared_;
    int rank_;
};

} // namespace dtf::core
