// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/Mission.h"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace dtf::core {

/// A mission file that cannot be used; what() is one line naming the file, the JSON path of the field
/// ("/subMissions/1/demonstrations/3/robots/7") and the problem.
class MissionFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The mission file format (JSON, "format": "dtf-mission", "version": "1.0" or "1.1"):
///
///     {"format": "dtf-mission", "version": "1.0", "generator": "dtf 0.3.0",
///      "name": "AB", "description": "...", "source": "...",
///      "arena": {"kind": "paper-hexagon",
///                "floor": [{"kind": "disc", "name": "white disc", "centre": [0, 0], "radius": 0.65,
///                           "colour": "white"},
///                          {"kind": "polygon", "name": "...", "vertices": [[x, y], ...], "colour": "black"},
///                          {"kind": "rectangle", "name": "...", "centre": [x, y], "size": [w, h],
///                           "angle": a, "colour": 0.25},
///                          {"kind": "half-plane", "name": "...", "normal": [x, y], "offset": c, "colour":
///                          0.5}],
///                "walls": [{"from": 0, "blocks": "all", "colour": "red"},
///                          {"from": 60, "blocks": [0, 1, 22, 23], "colour": "green"}, ...]},
///      "start": {"kind": "uniform"} | {"kind": "region", "region": {a floor patch without colour}}
///               | {"kind": "fixed", "poses": [[x, y, heading], ... 20 of them]},
///      "duration": 120,
///      "leadIn": {"controller": "--nstates 1 ...", "duration": 60, "walls": [...], "start": {...}},
///      "subMissions": [{"label": "A", "description": "...", "end": 60,
///                       "demonstrations": [{"robots": [[x, y], ... 20 of them], "note": "..."}, ...]}, ...]}
///
/// "leadIn" is optional (Mission::leadIn, written by DTF-2SO-seq for its second loop); its "controller" is
/// the FSM string of its machine.
///
/// Version 1.1 adds the "rectangle" patch (its width along `angle`, radians counter-clockwise from +x, and
/// its height across it). The writer writes "1.1" only for a mission with a rectangle (as a floor patch or
/// start region) and "1.0" for every other, so that a mission that uses nothing new is written byte for
/// byte as before. Patches, start regions and sub-missions must keep the rules of
/// core/mission/MissionRules.h (inside the arena, an area, a start region that holds the robots, ...), which
/// the editor keeps, and a file that breaks one is refused in the same words.
///
/// Readers ignore fields they do not know and accept any 1.x version; a newer major version is refused (the
/// rule of every versioned file, base/JsonFile.h).
/// Floor colours are "black", "gray" or "white" or a grey level in [0, 1]; wall colours are the colour
/// table's names. Demonstrated robots must lie inside the arena and be at least one body radius apart
/// (closer, two robots would be more than half on top of each other); see warnings() for milder problems.
class MissionFile {
public:
    static constexpr int kMajorVersion = 1;
    /// The newest minor version this program writes (for the missions that need it; see above).
    static constexpr int kMinorVersion = 1;

    /// Where the lead-in's machine goes: in the JSON (the file's FSM string), or apart, for a carrier with a
    /// form of its own for machines (the MPI wire sends it as dtf-controller JSON, core/mpi/MpiMessage.h);
    /// the "leadIn" object then has no "controller".
    enum class LeadInMachine { InJson, Apart };

    /// `source` names the file in messages.
    static Mission fromJson(const nlohmann::json& j, const std::string& source);
    /// The same for JSON written with LeadInMachine::Apart: `leadInMachine` becomes the lead-in's machine
    /// (when the JSON has a lead-in; it must then not be null).
    static Mission fromJson(const nlohmann::json& j, const std::string& source,
                            const sim::StateMachine* leadInMachine);
    static Mission load(const std::string& path);
    /// Parses text (the fuzz target's entry): as load(), for a file named `source`.
    static Mission parse(const std::string& text, const std::string& source);

    static nlohmann::json toJson(const Mission& m, LeadInMachine machine = LeadInMachine::InJson);
    /// Written atomically: a crash or kill mid-write leaves any previous file as it was.
    static void save(const Mission& m, const std::string& path);

    /// What a careful reader would want to know but that does not make the mission unusable: robots
    /// closer than a body diameter, robots whose body crosses a wall (as hand-placed demonstrations have).
    static std::vector<std::string> warnings(const Mission& m);

private:
    static Mission read(const nlohmann::json& j, const std::string& source, const sim::StateMachine* apart);
};

} // namespace dtf::core
