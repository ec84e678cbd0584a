// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/mission/MissionRules.h"

#include "base/JsonFile.h"
#include "base/RandomGenerator.h"
#include "sim/robot/Epuck.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace dtf::core {

using sim::FloorPatch;
using sim::Vec2;

namespace {

constexpr double kPi = 3.14159265358979323846;
/// How far a vertex may stand beyond the walls' centre line: rounding, not placement (the paper's triangles
/// end on the hexagon's vertices).
constexpr double kOutlineTolerance = 1e-6;

std::string centimetres(double metres) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f cm", 100.0 * metres);
    return text;
}

std::string point(Vec2 p) {
    char text[64];
    std::snprintf(text, sizeof text, "(%.3f, %.3f) m", p.x, p.y);
    return text;
}

/// Whether segments ab and cd share a point.
bool segmentsMeet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const auto side = [](Vec2 p, Vec2 q, Vec2 r) { return (q - p).cross(r - p); };
    const auto onSegment = [](Vec2 p, Vec2 q, Vec2 r) { // r on pq, given collinear
        return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
               r.y <= std::max(p.y, q.y);
    };
    const double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
        return true;
    }
    return (d1 == 0 && onSegment(c, d, a)) || (d2 == 0 && onSegment(c, d, b)) ||
           (d3 == 0 && onSegment(a, b, c)) || (d4 == 0 && onSegment(a, b, d));
}

std::optional<RuleBreach> polygonBreach(const sim::Arena& arena, const FloorPatch& patch) {
    const std::vector<Vec2>& v = patch.vertices();
    const char* corner = patch.isRectangle() ? "corner " : "vertex ";
    const std::size_t n = v.size();
    double worst = 0.0;
    std::size_t worstAt = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double beyond = -arena.signedDistanceToOutline(v[i]);
        if (beyond > worst) {
            worst = beyond;
            worstAt = i;
        }
    }
    if (worst > kOutlineTolerance) {
        return RuleBreach{"", "reaches outside the arena: " + std::string(corner) +
                                  std::to_string(worstAt + 1) + " at " + point(v[worstAt]) + " is " +
                                  centimetres(worst) + " beyond the wall"};
    }
    for (std::size_t i = 0; i < n; ++i) {
        if ((v[(i + 1) % n] - v[i]).length() < 1e-6) {
            return RuleBreach{"", std::string(corner) + std::to_string(i + 1) + " lies on " + corner +
                                      std::to_string((i + 1) % n + 1)};
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) {
                continue; // neighbours across the closing edge
            }
            if (segmentsMeet(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n])) {
                return RuleBreach{"", "crosses itself: the edge from vertex " + std::to_string(i + 1) +
                                          " meets the edge from vertex " + std::to_string(j + 1)};
            }
        }
    }
    return std::nullopt;
}

} // namespace

double patchArea(const FloorPatch& patch) {
    switch (patch.kind()) {
    case FloorPatch::Kind::Disc:
        return kPi * patch.radius() * patch.radius();
    case FloorPatch::Kind::HalfPlane:
        return std::numeric_limits<double>::infinity();
    case FloorPatch::Kind::Polygon: {
        const std::vector<Vec2>& v = patch.vertices();
        double twice = 0.0;
        for (std::size_t i = 0; i < v.size(); ++i) {
            twice += v[i].cross(v[(i + 1) % v.size()]);
        }
        return 0.5 * std::abs(twice);
    }
    }
    return 0.0;
}

std::optional<RuleBreach> patchBreach(const sim::Arena& arena, const FloorPatch& patch) {
    switch (patch.kind()) {
    case FloorPatch::Kind::HalfPlane: {
        for (const Vec2& corner : arena.vertices()) {
            if (patch.contains(corner)) {
                return std::nullopt;
            }
        }
        return RuleBreach{"", "lies outside the arena: it covers none of it"};
    }
    case FloorPatch::Kind::Disc: {
        const double beyond = patch.radius() - arena.signedDistanceToOutline(patch.centre());
        if (beyond > kOutlineTolerance) {
            return RuleBreach{"", "reaches outside the arena: its rim is " + centimetres(beyond) +
                                      " beyond the wall"};
        }
        break;
    }
    case FloorPatch::Kind::Polygon:
        if (auto b = polygonBreach(arena, patch)) {
            return b;
        }
        break;
    }
    if (const double area = patchArea(patch); area < kMinimumPatchArea) {
        char text[96];
        std::snprintf(text, sizeof text, "has next to no area: %.2f cm², at least %.0f cm²", 1e4 * area,
                      1e4 * kMinimumPatchArea);
        return RuleBreach{"", text};
    }
    return std::nullopt;
}

std::optional<RuleBreach> startBreach(const sim::Arena& arena, const sim::StartDistribution& start) {
    if (start.isFixed()) {
        const std::vector<sim::Pose>& poses = start.poses();
        if (poses.size() != static_cast<std::size_t>(Mission::kRobots)) {
            return RuleBreach{"poses", "must hold " + std::to_string(Mission::kRobots) + " poses, not " +
                                           std::to_string(poses.size())};
        }
        for (std::size_t i = 0; i < poses.size(); ++i) {
            if (arena.signedDistanceToOutline(poses[i].position) < sim::epuck::kBodyRadius) {
                return RuleBreach{"poses", "robot " + std::to_string(i + 1) + " is not inside the arena"};
            }
            for (std::size_t k = 0; k < i; ++k) {
                if ((poses[k].position - poses[i].position).length() < 2.0 * sim::epuck::kBodyRadius) {
                    return RuleBreach{"poses", "robot " + std::to_string(i + 1) + " overlaps robot " +
                                                   std::to_string(k + 1)};
                }
            }
        }
        return std::nullopt;
    }
    if (!start.region()) {
        return std::nullopt;
    }
    if (auto b = patchBreach(arena, *start.region())) {
        return RuleBreach{"region", b->problem};
    }
    // The trial draw: the same placement every run makes, so a region that holds them here holds them there
    // on most seeds; one that does not fails here as it would fail at the first run.
    base::RandomGenerator rng(1);
    try {
        start.draw(arena, Mission::kRobots, sim::epuck::kBodyRadius, rng);
    } catch (const std::invalid_argument& e) {
        return RuleBreach{"region", "cannot hold the " + std::to_string(Mission::kRobots) + " robots (" +
                                        e.what() + ")"};
    }
    return std::nullopt;
}

std::optional<RuleBreach> subMissionBreach(const Mission& mission, std::size_t k) {
    const SubMission& sub = mission.subMissions.at(k);
    if (sub.label.empty()) {
        return RuleBreach{"label", "must not be empty"};
    }
    for (std::size_t j = 0; j < mission.subMissions.size(); ++j) {
        if (j != k && mission.subMissions[j].label == sub.label) {
            return RuleBreach{"label", "\"" + sub.label + "\" is the label of " +
                                           (j < k ? "an earlier" : "a later") + " sub-mission"};
        }
    }
    const double previous = k == 0 ? 0.0 : mission.subMissions[k - 1].end;
    if (sub.end <= previous) {
        return RuleBreach{"end",
                          "must be later than " + (k == 0 ? std::string("0")
                                                          : "the previous sub-mission's end (" +
                                                                base::JsonField::format(previous) + " s)")};
    }
    if (sub.end > mission.duration + 1e-9) {
        return RuleBreach{"end", "is after the end of the mission (" +
                                     base::JsonField::format(mission.duration) + " s)"};
    }
    if (std::abs(sub.end / 0.1 - std::round(sub.end / 0.1)) > 1e-6) {
        return RuleBreach{"end", "must be a whole number of 100-ms control steps"};
    }
    if (sub.demonstrations.empty()) {
        return RuleBreach{"demonstrations", "a sub-mission needs at least one demonstration"};
    }
    return std::nullopt;
}

std::optional<std::pair<std::size_t, RuleBreach>> subMissionsBreach(const Mission& mission) {
    for (std::size_t k = 0; k < mission.subMissions.size(); ++k) {
        if (auto b = subMissionBreach(mission, k)) {
            return std::pair{k, *b};
        }
    }
    return std::nullopt;
}

std::string patchTitle(const std::vector<FloorPatch>& floor, std::size_t i) {
    const std::string n = "patch " + std::to_string(i + 1);
    return i < floor.size() && !floor[i].name().empty() ? n + " (" + floor[i].name() + ")" : n;
}

} // namespace dtf::core
