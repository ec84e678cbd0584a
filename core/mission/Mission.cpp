// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/mission/Mission.h"

#include "core/mission/RobotPlacement.h"
#include "sim/Simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dtf::core {

int stepsOf(double seconds) {
    return static_cast<int>(std::lround(seconds / sim::Simulation::kControlStep));
}

sim::Arena Mission::arena() const {
    // Built straight from the hexagon's geometry: an Arena builds its floor cache, so a throwaway paper
    // arena here would double the cost of every mission's arena.
    return sim::Arena(sim::Arena::paperHexagonVertices(), sim::Arena::kPaperBlocksPerWall, floor,
                      sim::WallSchedule(walls), sim::FloorPatch::kGray, sim::Arena::kPaperWallThickness);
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

Mission Mission::alone(std::size_t k) const {
    if (k >= subMissions.size()) {
        throw std::out_of_range("mission " + name + " has no sub-mission " + std::to_string(k + 1));
    }
    const double from = k == 0 ? 0.0 : subMissions[k - 1].end;
    Mission m = *this;
    m.name = name + "/" + subMissions[k].label;
    m.duration = subMissions[k].end - from;
    m.subMissions = {subMissions[k]};
    m.subMissions[0].end = m.duration;
    // Every event up to the start holds from time 0 on, in its order; later ones move by the start.
    for (sim::WallSchedule::Event& e : m.walls) {
        e.time = std::max(0.0, e.time - from);
    }
    return m;
}

Mission Mission::leadInMission() const {
    if (!leadIn) {
        throw std::logic_error("mission " + name + " has no lead-in");
    }
    Mission m;
    m.name = name + "/lead-in";
    m.arenaKind = arenaKind;
    m.floor = floor;
    m.walls = leadIn->walls;
    m.start = leadIn->start;
    m.duration = leadIn->duration;
    return m;
}

Mission Mission::paperTemplate() {
    Mission m;
    const sim::Arena paper = sim::Arena::paperHexagon();
    m.floor = paper.patches();
    m.walls = paper.schedule().events();
    return m;
}

Mission Mission::blank() {
    Mission m;
    m.name = "new mission";
    m.duration = 120.0;
    m.walls = paperWalls(m.duration);
    for (int k = 1; k <= 2; ++k) {
        SubMission s;
        s.label = std::to_string(k);
        s.end = 60.0 * k;
        s.demonstrations.push_back({centredGrid(kRobots), "drawn in DTF Studio"});
        m.subMissions.push_back(std::move(s));
    }
    m.source = "made in DTF Studio";
    return m;
}

std::vector<sim::WallSchedule::Event> Mission::paperWalls(double end) {
    std::vector<sim::WallSchedule::Event> e = {{0.0, sim::WallSchedule::kAllBlocks, sim::Colour::Red}};
    const std::vector<int> green = sim::Arena::paperGreenBlocks();
    for (int b : green) {
        e.push_back({0.0, b, sim::Colour::Green});
    }
    if (end > 60.0) {
        e.push_back({60.0, sim::WallSchedule::kAllBlocks, sim::Colour::Blue});
        for (int b : green) {
            e.push_back({60.0, b, sim::Colour::Green});
        }
    }
    return e;
}

Mission Mission::composite(const Mission& first, const Mission& second) {
    for (const Mission* m : {&first, &second}) {
        if (m->subMissions.size() != 1) {
            throw std::invalid_argument("mission " + m->name + " has " +
                                        std::to_string(m->subMissions.size()) +
                                        " sub-missions: a composite is made of two single sub-missions");
        }
    }
    Mission m = paperTemplate();
    m.name = first.name + second.name;
    m.floor = first.floor;
    m.start = first.start;
    m.duration = first.duration + second.duration;
    m.walls = paperWalls(m.duration);
    m.subMissions = {first.subMissions[0], second.subMissions[0]};
    m.subMissions[0].end = first.duration;
    m.subMissions[1].end = m.duration;
    m.description = "Composite mission " + m.name + ": " + first.subMissions[0].description + "; then " +
                    second.subMissions[0].description;
    m.source = first.source == second.source ? first.source : first.source + "; " + second.source;
    return m;
}

} // namespace dtf::core
