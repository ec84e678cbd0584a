// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/arena/WallSchedule.h"

#include <algorithm>

namespace dtf::sim {

WallSchedule::WallSchedule(std::vector<Event> events) : events_(std::move(events)) {
    std::stable_sort(events_.begin(), events_.end(),
                     [](const Event& a, const Event& b) { return a.time < b.time; });
}

WallSchedule WallSchedule::redBlueSwitch(const std::vector<int>& greenBlocks, double switchTime) {
    WallSchedule s;
    s.add({0.0, kAllBlocks, Colour::Red});
    s.add({switchTime, kAllBlocks, Colour::Blue});
    for (int b : greenBlocks) {
        s.add({switchTime, b, Colour::Green}); // after the switch event of the same time, so it wins
        s.add({0.0, b, Colour::Green});
    }
    return s;
}

void WallSchedule::add(Event e) {
    // Insert after every event of the same or earlier time, so the order given is kept.
    auto it = std::upper_bound(events_.begin(), events_.end(), e.time,
                               [](double t, const Event& x) { return t < x.time; });
    events_.insert(it, e);
}

void WallSchedule::coloursAt(double time, Colour* colours, int blockCount) const {
    std::fill(colours, colours + blockCount, Colour::Off);
    for (const Event& e : events_) {
        if (e.time > time) {
            break;
        }
        if (e.block == kAllBlocks) {
            std::fill(colours, colours + blockCount, e.colour);
        } else if (e.block >= 0 && e.block < blockCount) {
            colours[e.block] = e.colour;
        }
    }
}

} // namespace dtf::sim
