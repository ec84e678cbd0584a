// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// dtf-make-missions: writes the bundled missions/ (the five sub-missions A-E of the paper as 60-s missions,
// the twelve composite missions, each its two sub-missions in order). A maintainer's tool, kept so that
// anyone can see, and redo, how the demonstrations were made:
//
//   dtf-make-missions <demofruit-AB-demonstrations.json> <missions folder>
//
// A and B: the five public demonstrations of Demo-Fruit (the JSON given). C, D and E: made here the way
// a person placing 20 robots would, from fixed seeds so that the files are reproducible:
// - C "cover the whole arena": best-candidate placement (each robot at the farthest of 40 random points
//   from the robots already placed), which spreads robots evenly but never on a regular grid;
// - D and E "aggregate in the left (right) black triangle": a compact, not packed, group: points drawn
//   around a spot inside the triangle (varied per demonstration) with a spread of 12 cm, kept when inside
//   the triangle with the body clear of the walls and at least 8 cm from every robot already placed.
#include "base/RandomGenerator.h"
#include "core/mission/MissionFile.h"
#include "sim/robot/Epuck.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

using namespace dtf;
using sim::Vec2;

namespace {

constexpr double kHalfSqrt3 = 0.86602540378443864676;

struct Sub {
    std::string label;
    std::string description;
    std::vector<core::Demonstration> demonstrations;
};

std::vector<core::Demonstration> publicDemonstrations(const nlohmann::json& data, const std::string& key,
                                                      const std::string& what) {
    std::vector<core::Demonstration> out;
    int k = 0;
    for (const auto& demo : data.at(key)) {
        core::Demonstration d;
        for (const auto& p : demo) {
            d.robots.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
        }
        d.note = "public Demo-Fruit demonstration " + std::to_string(k++) + " of " + what;
        out.push_back(d);
    }
    return out;
}

bool clearOf(const std::vector<Vec2>& placed, Vec2 p, double gap) {
    for (const Vec2& q : placed) {
        if ((q - p).length() < gap) {
            return false;
        }
    }
    return true;
}

std::vector<core::Demonstration> coverTheArena(const sim::Arena& arena) {
    std::vector<core::Demonstration> out;
    for (int k = 0; k < 5; ++k) {
        base::RandomGenerator rng(1000 + static_cast<std::uint64_t>(k));
        std::vector<Vec2> placed;
        while (placed.size() < 20) {
            Vec2 best;
            double bestGap = -1.0;
            for (int c = 0; c < 40; ++c) {
                const Vec2 p{rng.uniform(-1.0, 1.0), rng.uniform(-kHalfSqrt3, kHalfSqrt3)};
                if (!arena.contains(p, sim::epuck::kBodyRadius + 0.02)) {
                    continue;
                }
                double gap = 1e9;
                for (const Vec2& q : placed) {
                    gap = std::min(gap, (q - p).length());
                }
                if (gap > bestGap) {
                    bestGap = gap;
                    best = p;
                }
            }
            if (bestGap > 2.0 * sim::epuck::kBodyRadius + 0.01) {
                placed.push_back(best);
            }
        }
        out.push_back(
            {placed, "made by dtf-make-missions: best-candidate placement (40 candidates per robot), seed " +
                         std::to_string(1000 + k)});
    }
    return out;
}

std::vector<core::Demonstration> inTriangle(const sim::Arena& arena, double side, std::uint64_t seedBase) {
    // The triangle (side * 0.5, +-sqrt3/2), (side, 0): inside it means x * side >= 0.5 within the arena.
    const sim::FloorPatch triangle = sim::FloorPatch::polygon(
        "triangle", {{side * 0.5, -kHalfSqrt3}, {side * 1.0, 0.0}, {side * 0.5, kHalfSqrt3}}, 0.0);
    std::vector<core::Demonstration> out;
    for (int k = 0; k < 5; ++k) {
        base::RandomGenerator rng(seedBase + static_cast<std::uint64_t>(k));
        // A spot of the triangle to gather around, somewhere between its centroid and its vertex.
        const Vec2 spot{side * rng.uniform(0.62, 0.74), rng.uniform(-0.12, 0.12)};
        std::vector<Vec2> placed;
        int tries = 0;
        while (placed.size() < 20) {
            const double spread = 0.12 + 0.02 * (tries / 2000); // widen if it gets crowded
            const Vec2 p = spot + Vec2{spread * rng.normal(), spread * rng.normal()};
            ++tries;
            if (triangle.contains(p) && arena.contains(p, sim::epuck::kBodyRadius + 0.005) &&
                clearOf(placed, p, 0.08)) {
                placed.push_back(p);
            }
        }
        out.push_back({placed, "made by dtf-make-missions: 20 robots around (" +
                                   std::to_string(spot.x).substr(0, 5) + ", " +
                                   std::to_string(spot.y).substr(0, 5) +
                                   ") with a 12-cm spread, inside the triangle, 8 cm apart; seed " +
                                   std::to_string(seedBase + k)});
    }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: dtf-make-missions <demofruit-AB-demonstrations.json> <missions folder>\n";
        return 2;
    }
    std::ifstream in(argv[1]);
    const nlohmann::json data = nlohmann::json::parse(in);
    const std::string source = data.at("source").get<std::string>();
    const sim::Arena arena = sim::Arena::paperHexagon();
    const std::filesystem::path out = argv[2];
    std::filesystem::create_directories(out);

    std::map<std::string, Sub> subs;
    subs["A"] = {"A", "aggregate on the white disc",
                 publicDemonstrations(data, "subMissionA", "sub-mission A")};
    subs["B"] = {"B", "line up along the walls, except the two walls that meet at the right vertex",
                 publicDemonstrations(data, "subMissionB", "sub-mission B")};
    subs["C"] = {"C", "cover the whole arena", coverTheArena(arena)};
    subs["D"] = {"D", "aggregate in the left black triangle", inTriangle(arena, -1.0, 2000)};
    subs["E"] = {"E", "aggregate in the right black triangle", inTriangle(arena, 1.0, 3000)};
    const std::string provenance =
        "A and B: the public Demo-Fruit demonstrations (" + source +
        "); C, D and E: made by app/tools/make_paper_missions.cpp (see its header)";

    const auto write = [&](const std::string& name, const std::vector<std::string>& labels) {
        core::Mission m = core::Mission::paperTemplate();
        m.name = name;
        m.duration = 60.0 * static_cast<double>(labels.size());
        m.walls = core::Mission::paperWalls(m.duration);
        m.source = provenance;
        for (std::size_t i = 0; i < labels.size(); ++i) {
            const Sub& s = subs.at(labels[i]);
            m.subMissions.push_back(
                {s.label, s.description, 60.0 * static_cast<double>(i + 1), s.demonstrations});
        }
        std::string description;
        for (std::size_t i = 0; i < labels.size(); ++i) {
            description += (i ? "; then " : "") + subs.at(labels[i]).description;
        }
        m.description = labels.size() == 1
                            ? "Sub-mission " + name + ": " + description + " (60 s)"
                            : "Composite mission " + name + ": " + description + " (60 s each)";
        const std::string path = (out / (name + ".json")).string();
        core::MissionFile::save(m, path);
        // What was written must read back, with its warnings shown to the maintainer.
        for (const std::string& w : core::MissionFile::warnings(core::MissionFile::load(path))) {
            std::cout << path << ": warning: " << w << "\n";
        }
        std::cout << "wrote " << path << "\n";
    };
    for (const char* s : {"A", "B", "C", "D", "E"}) {
        write(s, {s});
    }
    for (const char* pair : {"AB", "BA", "CB", "BC", "CD", "DC", "EA", "AE", "BE", "EB", "DE", "ED"}) {
        write(pair, {std::string(1, pair[0]), std::string(1, pair[1])});
    }
    return 0;
}
