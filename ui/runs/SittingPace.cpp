// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/SittingPace.h"

namespace dtf::ui {

void SittingPace::begin(long long usedBefore, double now) {
    usedBefore_ = usedBefore;
    counting_ = usedBefore <= 0; // a new run counts from its start
    fromUsed_ = 0;
    fromTime_ = now;
    left_.reset();
}

void SittingPace::report(long long used, long long budget, double now) {
    if (!counting_) {
        if (used < usedBefore_) {
            return; // still replaying what an earlier sitting did
        }
        // The pace counts from here: what came before it includes the replay.
        counting_ = true;
        fromUsed_ = used;
        fromTime_ = now;
        return;
    }
    const long long done = used - fromUsed_;
    const double elapsed = now - fromTime_;
    if (done <= 0 || elapsed <= 0.0) {
        return;
    }
    left_ = elapsed / static_cast<double>(done) * static_cast<double>(std::max(0LL, budget - used));
}

} // namespace dtf::ui
