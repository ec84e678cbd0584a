// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <optional>

namespace dtf::ui {

/// The time left of a design from the pace of this sitting alone: the experiments done since the job
/// began over the time it has run. A resumed run first replays what it had done (fast, from its logs),
/// so its sitting counts from the first report that reaches what the folder held, not from zero: the pace
/// of the whole run (hours of an earlier sitting, or a replay counted as work) says nothing of this one's.
class SittingPace {
public:
    /// A job begins at `now` (seconds on any clock), its folder holding `usedBefore` experiments.
    void begin(long long usedBefore, double now);
    /// A progress report: `used` of `budget` experiments at `now`.
    void report(long long used, long long budget, double now);
    /// Seconds left at the pace of this sitting; nothing until it has done something to measure.
    std::optional<double> secondsLeft() const { return left_; }

private:
    long long usedBefore_ = 0;
    bool counting_ = false; ///< past the replay of what the folder held
    long long fromUsed_ = 0;
    double fromTime_ = 0.0;
    std::optional<double> left_;
};

} // namespace dtf::ui
