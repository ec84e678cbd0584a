// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"
#include "core/design/DesignMethod.h"
#include "sim/control/StateMachine.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace dtf::core {

/// A design's score on fresh seeds, with the seeds, so that anyone can run it again: `dtf evaluate --run`
/// evaluates the controller on the same runs and prints the same L2, to the bit.
struct DesignScore {
    int runs = 0;
    std::uint64_t seed = 0;           ///< the evaluation's seed: run k simulates with runSeed(seed, k)
    std::vector<std::uint64_t> seeds; ///< each run's simulation seed, in order
    std::vector<std::string> subMissions;
    std::vector<double> distances; ///< d per sub-mission
    double l2 = 0.0;
};

/// The machine one apprenticeship loop kept: its best iteration by L2 on the estimation runs.
struct KeptIteration {
    int loop = 1;
    int iteration = 0;
    double l2 = 0.0;
    sim::StateMachine machine;
};

/// A finished design: what it kept and its score (a run folder's result.json, docs/run-folder.md).
///
/// Version 2 records the score's seeds; a version-1 file did not, and reads with the seeds every version-1
/// design scored with (DesignSeeds::score of its seed, its score runs).
struct DesignResult {
    static constexpr int kVersion = 2;

    std::string mission; ///< the mission's name
    DesignMethod method = DesignMethod::Mo;
    std::uint64_t seed = 1;
    int iterations = 0;        ///< apprenticeship iterations per loop (0: manual)
    long long budget = 0;      ///< experiments per race (0: manual)
    long long experiments = 0; ///< race experiments of the whole design
    std::vector<KeptIteration> best;
    ControllerDescription controller;
    DesignScore score;

    nlohmann::json json() const;
    /// `source` names the file in messages; throws RunFolderError naming the file and field.
    static DesignResult fromJson(const nlohmann::json& j, const std::string& source);
};

} // namespace dtf::core
