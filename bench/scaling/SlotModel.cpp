// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench/scaling/SlotModel.h"

#include <queue>

#include <algorithm>
#include <functional>
#include <set>
#include <tuple>

namespace dtf::bench {

SlotModel::Outcome SlotModel::run(const std::vector<const DesignTrace*>& designs) const {
    struct Open {
        std::size_t batch = 0; ///< the batch it waits for (or is about to put in)
        std::size_t next = 0;  ///< its next job not begun
        std::size_t left = 0;  ///< its jobs not finished
    };
    enum Kind { kJobEnd, kBatchIn, kDesignEnd };
    using Event = std::tuple<double, int, std::size_t>; // time, kind, design
    std::priority_queue<Event, std::vector<Event>, std::greater<>> events;
    std::vector<Open> state(designs.size());
    std::set<std::size_t> ready; // open designs with jobs not begun, by place
    const int most = maxOpen > 0 ? maxOpen : slots + 1;
    int free = slots, open = 0;
    double dispatcherFree = 0.0;
    std::size_t opened = 0;
    Outcome out;
    const auto begin = [&](double t) {
        while (open < most && opened < designs.size()) {
            const std::size_t d = opened++;
            ++open;
            const DesignTrace& trace = *designs[d];
            if (trace.batches.empty()) {
                events.emplace(t + trace.tail, kDesignEnd, d);
            } else {
                events.emplace(t + trace.batches[0].gap, kBatchIn, d);
            }
        }
    };
    const auto dispatch = [&](double t) {
        while (free > 0 && !ready.empty()) {
            const std::size_t d = *ready.begin();
            Open& s = state[d];
            const float job = designs[d]->batches[s.batch].jobs[s.next++];
            if (s.next == designs[d]->batches[s.batch].jobs.size()) {
                ready.erase(ready.begin());
            }
            --free;
            out.busySeconds += job;
            const double start = std::max(t, dispatcherFree);
            dispatcherFree = start + dispatchSeconds;
            out.dispatcherSeconds += dispatchSeconds;
            events.emplace(start + job + jobOverhead, kJobEnd, d);
        }
    };
    begin(0.0);
    double t = 0.0;
    while (!events.empty()) {
        const auto [when, kind, d] = events.top();
        events.pop();
        t = when;
        const DesignTrace& trace = *designs[d];
        Open& s = state[d];
        if (kind == kBatchIn) {
            s.next = 0;
            s.left = trace.batches[s.batch].jobs.size();
            if (s.left == 0) { // an empty batch returns at once
                events.emplace(t, kJobEnd, d);
                s.left = 1;
            } else {
                ready.insert(d);
            }
        } else if (kind == kJobEnd) {
            if (!trace.batches[s.batch].jobs.empty()) {
                ++free;
            }
            if (--s.left == 0) {
                ++s.batch;
                if (s.batch < trace.batches.size()) {
                    events.emplace(t + trace.batches[s.batch].gap, kBatchIn, d);
                } else {
                    events.emplace(t + trace.tail, kDesignEnd, d);
                }
            }
        } else {
            --open;
            begin(t);
        }
        dispatch(t);
    }
    out.wallSeconds = t;
    return out;
}

} // namespace dtf::bench
