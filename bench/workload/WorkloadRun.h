// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bench/workload/DesignWorkload.h"
#include "sim/Simulation.h"

#include <cstdint>

namespace dtf::bench {

/// What one run of a workload experiment cost.
struct WorkloadRun {
    double cpuSeconds = 0.0;  ///< thread CPU time of the steps (the set-up is not timed)
    sim::StepProfile profile; ///< per part of the step, when asked for
    /// Crowding: robot pairs whose centres are closer than 8 cm (touching or about to), averaged over the
    /// steps; measured only with the profile.
    double crowding = 0.0;
};

/// Runs one experiment as a design's race runs it. With `profile`, the simulation times its parts and the
/// crowding is measured after every step (both outside `cpuSeconds`' meaning: use an unprofiled run for
/// the time). With `hash`, every step's poses and RM3 outputs are hashed into it (FNV-1a), untimed.
/// Hashes one step's poses and RM3 outputs (proximity, ground, neighbours and their attraction, the
/// camera's counts and vectors) into h: FNV-1a over the bytes of every value.
void hashStep(const sim::Simulation& s, std::uint64_t& h);

WorkloadRun runWorkloadExperiment(const WorkloadExperiment& x, bool profile, std::uint64_t* hash = nullptr);

} // namespace dtf::bench
