// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/mission/Mission.h"

#include "sim/Simulation.h"

#include <cmath>

namespace dtf::core {

int stepsOf(double seconds) {
    return static_cast<int>(std::lround(seconds / sim::Simulation::kControlStep));
}

sim::Arena Mission::arena() const {
    // Built straight from the hexagon's geometry: an Arena builds its floor cache, so a throwaway paper
    // arena here would double the cost of every mission's arena.
    return sim::Arena(sim::Arena::paperHexagonVertices(), sim::Arena::kPaperBlocksPerWall, floor,
                      sim::WallSchedule(walls));
}

int Mission::steps() const {
    return stepsOf(duration);
}

std::vector<int> Mission::endSteps() const {
    std::vector<int> out;
    for (const SubMission& s : subMissions) {
        out.push_back(stepsOf(s.end));
    }
    return out;
}

Mission Mission::paperTemplate() {
    Mission m;
    const sim::Arena paper = sim::Arena::paperHexagon();
    m.floor = paper.patches();
    m.walls = paper.schedule().events();
    return m;
}

} // namespace dtf::core
