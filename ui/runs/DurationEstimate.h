// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DesignSettings.h"
#include "core/design/DesignTiming.h"

#include <QDateTime>
#include <QString>

#include <optional>
#include <vector>

namespace dtf::ui {

/// How long a design is expected to take on this machine, from what its recent designs cost: the CPU
/// seconds per experiment of the budget of the latest designs of the same method (of any racing method
/// when there is none; wall seconds times threads where no CPU time was measured), spread over the threads
/// asked for; the manual baseline from its own designs' seconds per score run. Nothing when no design has
/// measured it yet.
class DurationEstimate {
public:
    /// One finished design's settings, its timing.json and when it finished.
    struct Measured {
        core::DesignSettings settings;
        core::DesignTiming timing;
        QDateTime date;
    };
    /// How many of the latest designs an estimate takes the median of.
    static constexpr std::size_t kRecent = 10;

    explicit DurationEstimate(std::vector<Measured> designs) : designs_(std::move(designs)) {}

    struct Estimate {
        double seconds = 0.0;
        int basedOn = 0; ///< designs measured
        bool sameMethod = false;
    };
    /// `threads`: those the design will run on (0: every core).
    std::optional<Estimate> of(const core::DesignSettings& s, int threads) const;
    /// "expected ≈ 2 h 10 min (median of 6 recent DTF-2SO designs here)", or "no estimate yet".
    QString text(const core::DesignSettings& s, int threads) const;

    /// The experiments a design's budget spends in its races (both loops of a per-sub-mission method).
    static long long budgetExperiments(const core::DesignSettings& s);

private:
    std::vector<Measured> designs_;
};

} // namespace dtf::ui
