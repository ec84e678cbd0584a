// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Colour.h"

#include <vector>

namespace dtf::sim {

/// When each wall block shows which colour: a list of "from time t on, block b is colour c" events.
///
/// A block's colour at time t is the colour of the last event for it with time <= t (events at the
/// same time apply in the order given); before its first event a block is off.
class WallSchedule {
public:
    /// Applies to every block.
    static constexpr int kAllBlocks = -1;

    struct Event {
        double time = 0.0; ///< Seconds from the start of the run.
        int block = kAllBlocks;
        Colour colour = Colour::Off;
        bool operator==(const Event&) const = default;
    };

    WallSchedule() = default;
    explicit WallSchedule(std::vector<Event> events);

    /// The paper's schedule: the given green blocks always green, all others red for t < switchTime
    /// and blue from then on.
    static WallSchedule redBlueSwitch(const std::vector<int>& greenBlocks, double switchTime);

    void add(Event e);
    const std::vector<Event>& events() const { return events_; }

    /// Fills colours[0..blockCount) with the colours at time t.
    void coloursAt(double time, Colour* colours, int blockCount) const;

private:
    std::vector<Event> events_; // sorted by time, stable
};

} // namespace dtf::sim
