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
    // Exact values, so the floor patches and walls meet where docs/model.md, "Arena", says.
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
                 WallSchedule::redBlueSwitch(paperGreenBlocks(), 60.0), FloorPatch::kGray,
                 kPaperWallThickness);
}

Arena::Arena(std::vector<Vec2> vertices, int blocksPerWall, std::vector<FloorPatch> patches,
             WallSchedule schedule, double backgroundGrey, double wallThickness)
    : vertices_(std::move(vertices)), patches_(std::move(patches)), schedule_(std::move(schedule)),
      backgroundGrey_(backgroundGrey), wallThickness_(wallThickness), blocksPerWall_(blocksPerWall) {
    const std::size_t n = vertices_.size();
    if (n < 3) {
        throw std::invalid_argument("arena: needs at least 3 vertices");
    }
    if (blocksPerWall < 0) {
        throw std::invalid_argument("arena: negative number of blocks per wall");
    }
    if (!(wallThickness >= 0.0)) {
        throw std::invalid_argument("arena: negative wall thickness");
    }
    const double half = 0.5 * wallThickness;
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
        w.offset = w.inwardNormal.dot(a) + half; // the inner face; its ends are set below
        walls_.push_back(w);
        wallLeds_.emplace_back();
        lower_ = {std::min(lower_.x, a.x), std::min(lower_.y, a.y)};
        upper_ = {std::max(upper_.x, a.x), std::max(upper_.y, a.y)};
        for (int j = 0; j < blocksPerWall; ++j) {
            WallBlock blk;
            blk.wall = static_cast<int>(i);
            blk.position = j;
            blk.centre = a + (b - a) * ((j + 0.5) / blocksPerWall);
            const Vec2 front = w.inwardNormal * (half + kLedInset);
            blk.leds = {blk.centre - dir * kLedOffset + front, blk.centre + dir * kLedOffset + front};
            for (const Vec2& led : blk.leds) {
                wallLeds_.back().push_back({led, (led - a).dot(dir), static_cast<int>(blocks_.size())});
            }
            blocks_.push_back(blk);
        }
    }
    // The inner faces' corners: where consecutive faces meet (for a thickness of 0, the vertices).
    for (std::size_t i = 0; i < n; ++i) {
        Wall& w = walls_[i];
        const Wall& before = walls_[(i + n - 1) % n];
        const Wall& after = walls_[(i + 1) % n];
        const auto meet = [](const Wall& p, const Wall& q) {
            const double det = p.inwardNormal.cross(q.inwardNormal);
            return Vec2{(p.offset * q.inwardNormal.y - q.offset * p.inwardNormal.y) / det,
                        (q.offset * p.inwardNormal.x - p.offset * q.inwardNormal.x) / det};
        };
        w.a = half == 0.0 ? w.a : meet(before, w);
        w.b = half == 0.0 ? w.b : meet(w, after);
        innerVertices_.push_back(w.a);
        const Vec2 dir{w.inwardNormal.y, -w.inwardNormal.x};
        for (WallLed& led : wallLeds_[i]) { // along the inner face, as the camera walks it
            led.along = (led.position - w.a).dot(dir);
        }
    }
    floorGrid_ = FloorGrid(patches_, backgroundGrey_, lower_, upper_);
}

void Arena::setPatches(std::vector<FloorPatch> patches, bool cacheFloor) {
    patches_ = std::move(patches);
    floorGrid_ = cacheFloor ? FloorGrid(patches_, backgroundGrey_, lower_, upper_) : FloorGrid();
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

Vec2 Arena::pushedInside(Vec2 p, double clearance) const {
    for (int pass = 0; pass < 4; ++pass) {
        for (const Wall& w : walls_) {
            const double h = w.signedDistance(p);
            if (h < clearance) {
                p += w.inwardNormal * (clearance - h);
            }
        }
    }
    return p;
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
