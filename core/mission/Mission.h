// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/StartDistribution.h"
#include "sim/arena/Arena.h"
#include "sim/control/StateMachine.h"

#include <optional>
#include <string>
#include <vector>

namespace dtf::core {

/// One demonstration: where the 20 robots should be at the end of a sub-mission (metres).
struct Demonstration {
    std::vector<sim::Vec2> robots;
    std::string note; ///< where it comes from or how it was made
};

/// A sub-mission: a label ("A"), what it asks for in one line, when it ends, and its demonstrations.
struct SubMission {
    std::string label;
    std::string description;
    double end = 0.0; ///< seconds from the start of the mission
    std::vector<Demonstration> demonstrations;
};

/// What comes before a mission when it is the second half of a switched controller (DTF-2SO-seq's second
/// loop, docs/model.md, "Design methods"): the first controller runs its own stretch (the mission's floor
/// with the lead-in's walls, start and length) and the mission begins from the poses it leaves; there each
/// robot keeps running that controller until its switch fires (its camera sees a blue block), and the
/// mission's controller after. So the mission's controller is judged as the switch will hand it the swarm.
/// core/evaluation/MissionRun runs it.
struct LeadIn {
    sim::StateMachine machine;                   ///< what runs it (the file holds its FSM string)
    std::vector<sim::WallSchedule::Event> walls; ///< the wall colours during the lead-in
    sim::StartDistribution start;                ///< where the lead-in starts
    double duration = 0.0;                       ///< seconds
};

/// A mission as the user specified it: the arena (floor patches and wall colours), where the robots start,
/// how long it lasts, and its sub-missions in order. Read and written by MissionFile.
struct Mission {
    static constexpr int kRobots = 20;

    std::string name;
    std::string description;
    std::string arenaKind = "paper-hexagon";
    std::vector<sim::FloorPatch> floor;          ///< in order: later ones paint over earlier ones
    std::vector<sim::WallSchedule::Event> walls; ///< wall-colour events
    sim::StartDistribution start;                ///< uniform in the arena by default
    double duration = 120.0;                     ///< seconds
    std::vector<SubMission> subMissions;
    std::string source; ///< free text: where the demonstrations come from
    /// When set, each run starts where a run of the lead-in ends, and `start` is not used.
    std::optional<LeadIn> leadIn;

    /// The simulated arena: the hexagon with this mission's floor and wall colours.
    sim::Arena arena() const;
    /// Control steps of the whole mission and at the end of each sub-mission.
    int steps() const;
    std::vector<int> endSteps() const;

    /// Sub-mission k as a mission of its own, as DTF-2SO designs for it: from the end of the sub-mission
    /// before (or 0) to its own end, with the walls as they are over that stretch (times shifted to start at
    /// 0), a fresh start and only its own demonstrations.
    Mission alone(std::size_t k) const;

    /// The lead-in as a mission of its own (this floor, the lead-in's walls, start and length, no
    /// sub-missions). Throws std::logic_error when there is no lead-in.
    Mission leadInMission() const;

    /// The paper's arena and schedule, with no sub-missions yet (a template for the shipped missions).
    static Mission paperTemplate();
    /// A mission to make one's own from: the paper's hexagon with an empty floor and the paper's walls, a
    /// uniform start, two 60-s sub-missions labelled "1" and "2", each with one demonstration (the 20
    /// robots in a grid at the centre, core/mission/RobotPlacement.h, centredGrid).
    static Mission blank();
    /// The paper's wall schedule up to `end` seconds: the four blocks at the right vertex green, the others
    /// red, and blue from 60 s on when the mission lasts beyond it.
    static std::vector<sim::WallSchedule::Event> paperWalls(double end);
    /// A composite mission of two one-sub-mission missions, run one after the other ("A" then "B" gives
    /// "AB"): the first one's floor and start, the paper's walls, each sub-mission with its demonstrations
    /// and its own length.
    /// Throws std::invalid_argument when either does not hold exactly one sub-mission.
    static Mission composite(const Mission& first, const Mission& second);
};

/// The control step of every time in a mission file, rounded: 0.1 s.
int stepsOf(double seconds);

} // namespace dtf::core
