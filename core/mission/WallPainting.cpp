// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/mission/WallPainting.h"

#include <algorithm>
#include <set>

namespace dtf::core {

using Event = sim::WallSchedule::Event;

std::vector<double> wallChangeTimes(const WallEvents& events) {
    std::set<double> times;
    for (const Event& e : events) {
        times.insert(e.time);
    }
    return {times.begin(), times.end()};
}

WallEvents paintedWalls(const WallEvents& events, const std::vector<int>& blocks, double from,
                        sim::Colour colour, int blockCount) {
    const std::set<int> painted(blocks.begin(), blocks.end());
    const bool all = static_cast<int>(painted.size()) >= blockCount;
    WallEvents kept;
    for (const Event& e : events) {
        if (e.time < from) {
            kept.push_back(e);
        } else if (e.block == sim::WallSchedule::kAllBlocks) {
            for (int b = 0; b < blockCount && !all; ++b) {
                if (!painted.count(b)) {
                    kept.push_back({e.time, b, e.colour});
                }
            }
        } else if (!all && !painted.count(e.block)) {
            kept.push_back(e);
        }
    }
    // After every event up to `from` (those at `from` apply first, ours after), before the later ones.
    const auto at = std::find_if(kept.begin(), kept.end(), [from](const Event& e) { return e.time > from; });
    WallEvents added;
    if (all) {
        added.push_back({from, sim::WallSchedule::kAllBlocks, colour});
    } else {
        for (int b : painted) {
            added.push_back({from, b, colour});
        }
    }
    kept.insert(at, added.begin(), added.end());
    return kept;
}

WallEvents movedWallChange(const WallEvents& events, double from, double to) {
    WallEvents out = events;
    for (Event& e : out) {
        if (e.time == from) {
            e.time = to;
        }
    }
    std::stable_sort(out.begin(), out.end(), [](const Event& a, const Event& b) { return a.time < b.time; });
    return out;
}

std::vector<sim::Colour> wallColoursAt(const WallEvents& events, double seconds, int blockCount) {
    std::vector<sim::Colour> colours(static_cast<std::size_t>(blockCount), sim::Colour::Off);
    sim::WallSchedule(events).coloursAt(seconds, colours.data(), blockCount);
    return colours;
}

} // namespace dtf::core
