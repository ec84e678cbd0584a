// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/mission/WallPainting.h"

#include <algorithm>
#include <map>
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

WallEvents tidiedWalls(const WallEvents& events, int blockCount) {
    const std::size_t n = static_cast<std::size_t>(blockCount);
    std::vector<sim::Colour> previous(n, sim::Colour::Off); // before its first event a block is off
    WallEvents out;
    for (double t : wallChangeTimes(events)) {
        const std::vector<sim::Colour> now = wallColoursAt(events, t, blockCount);
        WallEvents changed;
        for (std::size_t b = 0; b < n; ++b) {
            if (now[b] != previous[b]) {
                changed.push_back({t, static_cast<int>(b), now[b]});
            }
        }
        // The other way to say it: every block in the most common colour, then the others.
        std::map<sim::Colour, int> count;
        for (sim::Colour c : now) {
            ++count[c];
        }
        const auto common = std::max_element(
            count.begin(), count.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
        WallEvents whole = {{t, sim::WallSchedule::kAllBlocks, common->first}};
        for (std::size_t b = 0; b < n; ++b) {
            if (now[b] != common->first) {
                whole.push_back({t, static_cast<int>(b), now[b]});
            }
        }
        const WallEvents& shorter = whole.size() < changed.size() ? whole : changed;
        out.insert(out.end(), shorter.begin(), shorter.end());
        previous = now;
    }
    return out;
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
    return tidiedWalls(kept, blockCount);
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
