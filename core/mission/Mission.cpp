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
    const sim::Arena hexagon = sim::Arena::paperHexagon();
    return sim::Arena(hexagon.vertices(), hexagon.blocksPerWall(), floor, sim::WallSchedule(walls));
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
