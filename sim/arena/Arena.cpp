// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/arena/Arena.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dtf::sim {

namespace {
constexpr double kHalfSqrt3 = 0.86602540378443864676;
} // namespace

std::vector<int> Arena::paperGreenBlocks() {
    // Wall 0 runs from vertex (1, 0) to (0.5, sqrt3/2), wall 5 from (0.5, -sqrt3/2) back to (1, 0):
    // the two blocks of each next to (1, 0).
    return {0, 1, 22, 23};
}

std::vector<Vec2> Arena::paperHexagonVertices() {
    // Exact values, so the floor patches and walls meet where the spec says.
    return {{1.0, 0.0},  {0.5, kHalfSqrt3},   {-0.5, kHalfSqrt3},
            {-1.0, 0.0}, {-0.5, -kHalfSqrt3}, {0.5, -kHalfSqrt3}};
}

Arena Arena::paperHexagon() {
    std::vector<FloorPatch> patches;
    patches.push_back(FloorPatch::disc("white disc", {0.0, 0.0}, 0.65, FloorPatch::kWhite));
    patches.push_back(FloorPatch::polygon(
        "right triangle", {{0.5, -kHalfSqrt3}, {1.0, 0.0}, {0.5, kHalfSqrt3}}, FloorPatch::kBlack));
    patches.push_back(FloorPatch::polygon(
        "left triangle", {{-0.5, kHalfSqrt3}, {-1.0, 0.0}, {-0.5, -kHalfSqrt3}}, FloorPatch::kBlack));
    return Arena(paperHexagonVertices(), kPaperBlocksPerWall, std::move(patches),
                 WallSchedule::redBlueSwitch(paperGreenBlocks(), 60.0));
}

Arena::Arena(std::vector<Vec2> vertices, int blocksPerWall, std::vector<FloorPatch> patches,
             WallSchedule schedule, double backgroundGrey)
    : vertices_(std::move(vertices)), patches_(std::move(patches)), schedule_(std::move(schedule)),
      backgroundGrey_(backgroundGrey), blocksPerWall_(blocksPerWall) {
    const std::size_t n = vertices_.size();
    if (n < 3) {
        throw std::invalid_argument("arena: needs at least 3 vertices");
    }
    if (blocksPerWall < 0) {
        throw std::invalid_argument("arena: negative number of blocks per wall");
    }
    lower_ = upper_ = vertices_[0];
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = vertices_[i];
        const Vec2 b = vertices_[(i + 1) % n];
        const Vec2 c = vertices_[(i + 2) % n];
        if ((b - a).cross(c - b) <= 0.0) {
            throw std::invalid_argument("arena: vertices must form a convex polygon, counter-clockwise");
        }
        const Vec2 dir = (b - a) / (b - a).length();
        Wall w{a, b, {-dir.y, dir.x}, 0.0};
        w.offset = w.inwardNormal.dot(a);
        walls_.push_back(w);
        wallLeds_.emplace_back();
        lower_ = {std::min(lower_.x, a.x), std::min(lower_.y, a.y)};
        upper_ = {std::max(upper_.x, a.x), std::max(upper_.y, a.y)};
        for (int j = 0; j < blocksPerWall; ++j) {
            WallBlock blk;
            blk.wall = static_cast<int>(i);
            blk.position = j;
            blk.centre = a + (b - a) * ((j + 0.5) / blocksPerWall);
            blk.leds = {blk.centre - dir * kLedOffset, blk.centre + dir * kLedOffset};
            for (const Vec2& led : blk.leds) {
                wallLeds_.back().push_back({led, (led - a).dot(dir), static_cast<int>(blocks_.size())});
            }
            blocks_.push_back(blk);
        }
    }
    floorGrid_ = FloorGrid(patches_, backgroundGrey_, lower_, upper_);
}

double Arena::area() const {
    double twice = 0.0;
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
        twice += vertices_[i].cross(vertices_[(i + 1) % vertices_.size()]);
    }
    return 0.5 * twice;
}

double Arena::signedDistanceToWalls(Vec2 p) const {
    double d = std::numeric_limits<double>::infinity();
    for (const Wall& w : walls_) {
        d = std::min(d, w.signedDistance(p));
    }
    return d;
}

double Arena::floorGreyExact(Vec2 p) const {
    // Later patches paint over earlier ones: the last one containing p decides.
    for (auto it = patches_.rbegin(); it != patches_.rend(); ++it) {
        if (it->contains(p)) {
            return it->grey();
        }
    }
    return backgroundGrey_;
}

} // namespace dtf::sim
