// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/mission/MissionFile.h"

#include "base/AtomicFile.h"
#include "base/JsonFile.h"
#include "base/ReadFile.h"
#include "core/Version.h"
#include "core/control/FsmString.h"
#include "core/mission/MissionRules.h"
#include "sim/robot/Epuck.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace dtf::core {

using nlohmann::json;
using sim::Colour;
using sim::FloorPatch;
using sim::Vec2;

namespace {

using Field = base::JsonField;

/// A point written [x, y].
Vec2 pointOf(const Field& f) {
    if (f.size() != 2) {
        f.fail("must be [x, y]");
    }
    return {f[0].number(), f[1].number()};
}

double greyOf(const Field& f) {
    if (f.raw().is_string()) {
        const std::string s = f.string();
        if (s == "black") {
            return FloorPatch::kBlack;
        }
        if (s == "gray" || s == "grey") {
            return FloorPatch::kGray;
        }
        if (s == "white") {
            return FloorPatch::kWhite;
        }
        f.fail("must be \"black\", \"gray\", \"white\" or a grey level in [0, 1], not \"" + s + "\"");
    }
    return f.numberIn(0.0, 1.0, "[0, 1]");
}

json greyJson(double g) {
    if (g == FloorPatch::kBlack) {
        return "black";
    }
    if (g == FloorPatch::kGray) {
        return "gray";
    }
    if (g == FloorPatch::kWhite) {
        return "white";
    }
    return g;
}

FloorPatch patchOf(const Field& f, bool withColour) {
    const std::string kind = f["kind"].string();
    const std::string name = f.optionalString("name");
    const double grey = withColour ? greyOf(f["colour"]) : FloorPatch::kWhite;
    if (kind == "disc") {
        const Vec2 c = pointOf(f["centre"]);
        const double r = f["radius"].number();
        if (r <= 0.0) {
            f["radius"].fail("must be positive");
        }
        return FloorPatch::disc(name, c, r, grey);
    }
    if (kind == "rectangle") { // format 1.1
        const Vec2 c = pointOf(f["centre"]);
        const Vec2 size = pointOf(f["size"]);
        if (!(size.x > 0.0) || !(size.y > 0.0)) {
            f["size"].fail("a rectangle's width and height must be positive");
        }
        const double angle = f.has("angle") ? f["angle"].number() : 0.0;
        return FloorPatch::rectangle(name, c, size, angle, grey);
    }
    if (kind == "polygon") {
        const Field v = f["vertices"];
        if (v.size() < 3) {
            v.fail("a polygon needs at least 3 vertices, not " + std::to_string(v.size()));
        }
        std::vector<Vec2> points;
        for (std::size_t i = 0; i < v.size(); ++i) {
            points.push_back(pointOf(v[i]));
        }
        try {
            return FloorPatch::polygon(name, points, grey);
        } catch (const std::invalid_argument& e) {
            v.fail(e.what());
        }
    }
    if (kind == "half-plane") {
        const Vec2 n = pointOf(f["normal"]);
        if (n.squaredLength() == 0.0) {
            f["normal"].fail("must not be zero");
        }
        return FloorPatch::halfPlane(name, n, f["offset"].number(), grey);
    }
    f["kind"].fail("must be \"disc\", \"rectangle\", \"polygon\" or \"half-plane\", not \"" + kind + "\"");
}

json patchJson(const FloorPatch& p, bool withColour) {
    json j;
    switch (p.kind()) {
    case FloorPatch::Kind::Disc:
        j = {{"kind", "disc"}, {"centre", {p.centre().x, p.centre().y}}, {"radius", p.radius()}};
        break;
    case FloorPatch::Kind::Polygon: {
        if (p.isRectangle()) {
            j = {{"kind", "rectangle"},
                 {"centre", {p.centre().x, p.centre().y}},
                 {"size", {p.size().x, p.size().y}},
                 {"angle", p.angle()}};
            break;
        }
        json v = json::array();
        for (const Vec2& q : p.vertices()) {
            v.push_back({q.x, q.y});
        }
        j = {{"kind", "polygon"}, {"vertices", v}};
        break;
    }
    case FloorPatch::Kind::HalfPlane:
        j = {{"kind", "half-plane"}, {"normal", {p.normal().x, p.normal().y}}, {"offset", p.offset()}};
        break;
    }
    if (!p.name().empty()) {
        j["name"] = p.name();
    }
    if (withColour) {
        j["colour"] = greyJson(p.grey());
    }
    return j;
}

Colour colourOf(const Field& f) {
    const std::string s = f.string();
    if (const auto c = sim::colourFromName(s)) {
        return *c;
    }
    f.fail("must be a colour: off, green, blue, red, yellow, magenta or cyan, not \"" + s + "\"");
}

/// A wall schedule: a list of {from, colour, blocks}.
std::vector<sim::WallSchedule::Event> wallsOf(const Field& walls) {
    const int blocks =
        static_cast<int>(sim::Arena::paperHexagonVertices().size()) * sim::Arena::kPaperBlocksPerWall;
    std::vector<sim::WallSchedule::Event> out;
    for (std::size_t i = 0; i < walls.size(); ++i) {
        const Field e = walls[i];
        const double from = e["from"].numberIn(0.0, 1e6, "[0, 1e6] seconds");
        const Colour c = colourOf(e["colour"]);
        const Field b = e["blocks"];
        if (b.raw().is_string()) {
            if (b.string() != "all") {
                b.fail("must be \"all\" or a list of block indices 0.." + std::to_string(blocks - 1));
            }
            out.push_back({from, sim::WallSchedule::kAllBlocks, c});
        } else {
            for (std::size_t k = 0; k < b.size(); ++k) {
                out.push_back({from, b[k].integerIn(0, blocks - 1), c});
            }
        }
    }
    return out;
}

json wallsJson(const std::vector<sim::WallSchedule::Event>& events) {
    json walls = json::array();
    for (const sim::WallSchedule::Event& e : events) {
        json w = {{"from", e.time}, {"colour", std::string(sim::colourName(e.colour))}};
        if (e.block == sim::WallSchedule::kAllBlocks) {
            w["blocks"] = "all";
        } else {
            w["blocks"] = json::array({e.block});
        }
        walls.push_back(w);
    }
    return walls;
}

/// A start: uniform, uniform in a region, or fixed poses (checked against the arena and each other).
sim::StartDistribution startOf(const Field& start, const sim::Arena& world) {
    const std::string kind = start["kind"].string();
    if (kind == "uniform") {
        return sim::StartDistribution::uniform();
    }
    if (kind == "region") {
        return sim::StartDistribution::uniformIn(patchOf(start["region"], false));
    }
    if (kind != "fixed") {
        start["kind"].fail("must be \"uniform\", \"region\" or \"fixed\", not \"" + kind + "\"");
    }
    const Field poses = start["poses"];
    if (poses.size() != Mission::kRobots) {
        poses.fail("must hold " + std::to_string(Mission::kRobots) + " poses, not " +
                   std::to_string(poses.size()));
    }
    std::vector<sim::Pose> list;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const Field p = poses[i];
        if (p.size() != 3) {
            p.fail("must be [x, y, heading]");
        }
        const sim::Pose pose{{p[0].number(), p[1].number()}, p[2].number()};
        if (world.signedDistanceToOutline(pose.position) < sim::epuck::kBodyRadius) {
            p.fail("the robot is not inside the arena");
        }
        for (std::size_t k = 0; k < list.size(); ++k) {
            if ((list[k].position - pose.position).length() < 2.0 * sim::epuck::kBodyRadius) {
                p.fail("overlaps the robot of pose " + std::to_string(k + 1));
            }
        }
        list.push_back(pose);
    }
    return sim::StartDistribution::fixed(list);
}

json startJson(const sim::StartDistribution& start) {
    if (start.isFixed()) {
        json poses = json::array();
        for (const sim::Pose& p : start.poses()) {
            poses.push_back({p.position.x, p.position.y, p.heading});
        }
        return {{"kind", "fixed"}, {"poses", poses}};
    }
    if (start.region()) {
        return {{"kind", "region"}, {"region", patchJson(*start.region(), false)}};
    }
    return {{"kind", "uniform"}};
}

/// Whether a mission needs format 1.1 to be written: a rectangle anywhere (the floor, a start region).
bool needsRectangles(const Mission& m) {
    const auto rectangle = [](const sim::StartDistribution& s) {
        return s.region() && s.region()->isRectangle();
    };
    for (const FloorPatch& p : m.floor) {
        if (p.isRectangle()) {
            return true;
        }
    }
    return rectangle(m.start) || (m.leadIn && rectangle(m.leadIn->start));
}

} // namespace

Mission MissionFile::fromJson(const json& j, const std::string& source) {
    return fromJson(j, source, nullptr);
}

Mission MissionFile::fromJson(const json& j, const std::string& source,
                              const sim::StateMachine* leadInMachine) {
    try {
        return read(j, source, leadInMachine);
    } catch (const base::JsonFileError& e) {
        throw MissionFileError(e.what());
    } catch (const json::exception& e) { // a type the checks did not foresee
        throw MissionFileError(source + ": " + base::jsonErrorText(e));
    }
}

Mission MissionFile::read(const json& j, const std::string& source, const sim::StateMachine* apart) {
    const Field root(j, source);
    base::checkFormatVersion(root, "dtf-mission", kMajorVersion, base::VersionForm::Text);
    Mission m;
    m.name = root.optionalString("name");
    m.description = root.optionalString("description");
    m.source = root.optionalString("source");

    // Arena.
    const Field arena = root["arena"];
    m.arenaKind = arena["kind"].string();
    if (m.arenaKind != "paper-hexagon") {
        arena["kind"].fail("only \"paper-hexagon\" is known, not \"" + m.arenaKind + "\"");
    }
    if (arena.has("floor")) {
        const Field floor = arena["floor"];
        for (std::size_t i = 0; i < floor.size(); ++i) {
            m.floor.push_back(patchOf(floor[i], true));
        }
    }
    if (arena.has("walls")) {
        m.walls = wallsOf(arena["walls"]);
    }

    // Duration, then start (fixed poses are checked against the arena).
    m.duration = root["duration"].numberIn(0.1, 1e5, "[0.1, 100000] seconds");
    const sim::Arena world = m.arena();
    // The rules the editor keeps too (core/mission/MissionRules.h), in the same words.
    for (std::size_t i = 0; i < m.floor.size(); ++i) {
        if (const auto breach = patchBreach(world, m.floor[i])) {
            arena["floor"][i].fail(breach->problem);
        }
    }
    if (root.has("start")) {
        m.start = startOf(root["start"], world);
        if (const auto breach = startBreach(world, m.start)) {
            root["start"][breach->field].fail(breach->problem);
        }
    }
    // A lead-in (written by DTF-2SO-seq for its second loop).
    if (root.has("leadIn")) {
        const Field f = root["leadIn"];
        LeadIn in;
        if (apart != nullptr) {
            in.machine = *apart;
        } else {
            const Field c = f["controller"];
            try {
                in.machine = parseFsmString(c.string());
            } catch (const FsmStringError& e) {
                c.fail(e.what());
            }
        }
        in.duration = f["duration"].numberIn(0.1, 1e5, "[0.1, 100000] seconds");
        if (f.has("walls")) {
            in.walls = wallsOf(f["walls"]);
        }
        Mission leadInMission = m;
        leadInMission.walls = in.walls;
        if (f.has("start")) {
            in.start = startOf(f["start"], leadInMission.arena());
            if (const auto breach = startBreach(world, in.start)) {
                f["start"][breach->field].fail(breach->problem);
            }
        }
        m.leadIn = std::move(in);
    }

    // Sub-missions.
    const Field subs = root["subMissions"];
    if (subs.size() == 0) {
        subs.fail("a mission needs at least one sub-mission");
    }
    for (std::size_t s = 0; s < subs.size(); ++s) {
        const Field f = subs[s];
        SubMission sub;
        sub.label = f["label"].string();
        sub.description = f.optionalString("description");
        sub.end = f["end"].number();
        // Label and end by the rules the editor keeps (the demonstrations are read below).
        {
            Mission sofar;
            sofar.duration = m.duration;
            sofar.subMissions = m.subMissions;
            sofar.subMissions.push_back(sub);
            sofar.subMissions.back().demonstrations.push_back({});
            if (const auto breach = subMissionBreach(sofar, s)) {
                f[breach->field].fail(breach->problem);
            }
        }
        const Field demos = f["demonstrations"];
        if (demos.size() == 0) {
            demos.fail("a sub-mission needs at least one demonstration");
        }
        for (std::size_t d = 0; d < demos.size(); ++d) {
            const Field demo = demos[d];
            const Field robots = demo["robots"];
            if (robots.size() != Mission::kRobots) {
                robots.fail("has " + std::to_string(robots.size()) + " robots, a demonstration shows " +
                            std::to_string(Mission::kRobots));
            }
            Demonstration out;
            out.note = demo.optionalString("note");
            for (std::size_t r = 0; r < robots.size(); ++r) {
                const Vec2 p = pointOf(robots[r]);
                if (world.signedDistanceToOutline(p) < 0.0) {
                    robots[r].fail("robot " + std::to_string(r + 1) + " at (" + Field::format(p.x) + ", " +
                                   Field::format(p.y) + ") is outside the arena");
                }
                for (std::size_t k = 0; k < out.robots.size(); ++k) {
                    if ((out.robots[k] - p).length() < sim::epuck::kBodyRadius) {
                        robots[r].fail("robot " + std::to_string(r + 1) + " lies on top of robot " +
                                       std::to_string(k + 1) + " (centres " +
                                       Field::format((out.robots[k] - p).length()) +
                                       " m apart, less than a body radius)");
                    }
                }
                out.robots.push_back(p);
            }
            sub.demonstrations.push_back(std::move(out));
        }
        m.subMissions.push_back(std::move(sub));
    }
    return m;
}

Mission MissionFile::parse(const std::string& text, const std::string& source) {
    json j;
    try {
        j = base::parseJson(text, source); // the line and column (also of a number too large for a double)
    } catch (const base::JsonFileError& e) {
        throw MissionFileError(e.what());
    }
    return fromJson(j, source);
}

Mission MissionFile::load(const std::string& path) {
    const std::optional<std::string> text = base::readFile(path);
    if (!text) {
        throw MissionFileError(path + ": cannot be read");
    }
    return parse(*text, path);
}

json MissionFile::toJson(const Mission& m, LeadInMachine machine) {
    json j;
    j["format"] = "dtf-mission";
    // 1.0 unless the mission needs what 1.1 added, so that every older mission writes as it always did (its
    // identity, a hash of this text, groups committed results).
    j["version"] =
        std::to_string(kMajorVersion) + "." + std::to_string(needsRectangles(m) ? kMinorVersion : 0);
    j["generator"] = "dtf " + std::string(programVersion());
    if (!m.name.empty()) {
        j["name"] = m.name;
    }
    if (!m.description.empty()) {
        j["description"] = m.description;
    }
    if (!m.source.empty()) {
        j["source"] = m.source;
    }
    json floor = json::array();
    for (const FloorPatch& p : m.floor) {
        floor.push_back(patchJson(p, true));
    }
    const json walls = wallsJson(m.walls);
    j["arena"] = {{"kind", m.arenaKind}, {"floor", floor}, {"walls", walls}};
    j["start"] = startJson(m.start);
    j["duration"] = m.duration;
    if (m.leadIn) {
        j["leadIn"] = {{"duration", m.leadIn->duration},
                       {"walls", wallsJson(m.leadIn->walls)},
                       {"start", startJson(m.leadIn->start)}};
        if (machine == LeadInMachine::InJson) {
            j["leadIn"]["controller"] = formatFsmString(m.leadIn->machine);
        }
    }
    json subs = json::array();
    for (const SubMission& s : m.subMissions) {
        json demos = json::array();
        for (const Demonstration& d : s.demonstrations) {
            json robots = json::array();
            for (const Vec2& p : d.robots) {
                robots.push_back({p.x, p.y});
            }
            json demo = {{"robots", robots}};
            if (!d.note.empty()) {
                demo["note"] = d.note;
            }
            demos.push_back(demo);
        }
        subs.push_back(
            {{"label", s.label}, {"description", s.description}, {"end", s.end}, {"demonstrations", demos}});
    }
    j["subMissions"] = subs;
    return j;
}

void MissionFile::save(const Mission& m, const std::string& path) {
    base::AtomicFile::writeAll(path, toJson(m).dump(1) + "\n");
}

std::vector<std::string> MissionFile::warnings(const Mission& m) {
    std::vector<std::string> out;
    const sim::Arena world = m.arena();
    for (const SubMission& s : m.subMissions) {
        for (std::size_t d = 0; d < s.demonstrations.size(); ++d) {
            const auto& robots = s.demonstrations[d].robots;
            int overlapping = 0, crossing = 0;
            for (std::size_t i = 0; i < robots.size(); ++i) {
                crossing += !world.contains(robots[i], sim::epuck::kBodyRadius);
                for (std::size_t k = 0; k < i; ++k) {
                    overlapping += (robots[i] - robots[k]).length() < 2.0 * sim::epuck::kBodyRadius;
                }
            }
            const std::string where =
                "sub-mission " + s.label + ", demonstration " + std::to_string(d + 1) + ": ";
            if (overlapping > 0) {
                out.push_back(where + std::to_string(overlapping) +
                              " pairs of robots closer than a body diameter");
            }
            if (crossing > 0) {
                out.push_back(where + std::to_string(crossing) +
                              (crossing == 1 ? " robot whose body crosses" : " robots whose bodies cross") +
                              " a wall");
            }
        }
    }
    return out;
}

} // namespace dtf::core
