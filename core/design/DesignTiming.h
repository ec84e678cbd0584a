// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace dtf::core {

/// How long a design took, over all its sittings (a run stopped and resumed twice has three): kept beside
/// the result, not in it, so that a resumed design's result is the same file as an uninterrupted one's.
/// The design rewrites it as it goes, so a sitting that is killed still counts up to its last race step.
struct DesignTiming {
    static constexpr int kVersion = 2;

    double seconds = 0.0;    ///< wall time of every sitting
    double cpuSeconds = 0.0; ///< CPU time of the design's own thread and of its simulations, every sitting
    long long experimentsRun = 0; ///< race experiments simulated (not replayed from a log)
    int sittings = 0;
    int threads = 0; ///< of the last sitting (0: every core)
    /// The slot-seconds the pool it ran on offered during its sittings, and those spent simulating (its
    /// own simulations and, in an experiment, the other designs' on the same pool): version 2 on.
    double slotSeconds = 0.0;
    double busySlotSeconds = 0.0;

    /// The share of the pool's slot time spent simulating while it ran (0 when not measured).
    double busyShare() const { return slotSeconds > 0.0 ? busySlotSeconds / slotSeconds : 0.0; }

    nlohmann::json json() const;
    /// Also reads the file of versions before it had a format: one sitting's "seconds" and
    /// "cpuSecondsHere".
    static DesignTiming fromJson(const nlohmann::json& j, const std::string& source);
};

} // namespace dtf::core
