// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Colour.h"
#include "sim/arena/FloorGrid.h"
#include "sim/arena/FloorPatch.h"
#include "sim/arena/WallSchedule.h"
#include "sim/math/Vec2.h"

#include <array>
#include <vector>

namespace dtf::sim {

/// The inner face of one straight wall of the arena, from a to b with the arena on its left: what robots
/// touch and sensors see.
struct Wall {
    Vec2 a, b;
    Vec2 inwardNormal;   ///< Unit normal pointing into the arena.
    double offset = 0.0; ///< inwardNormal.dot(p) - offset is the signed distance of p, positive inside.

    double signedDistance(Vec2 p) const { return inwardNormal.dot(p) - offset; }
};

/// One RGB block of a wall, with its two LEDs just in front of the inner face.
struct WallBlock {
    int wall = 0;     ///< Index of the wall it belongs to.
    int position = 0; ///< 0.. blocksPerWall-1 from the wall's start vertex.
    Vec2 centre;      ///< on the wall's centre line
    std::array<Vec2, 2> leds;
};

/// One LED of a wall block, with its distance along its wall from the wall's start vertex.
struct WallLed {
    Vec2 position;
    double along = 0.0;
    int block = 0;
};

/// The arena: a convex polygon of walls made of RGB blocks, a painted floor and a wall colour schedule.
///
/// The polygon is the walls' centre line; walls have a thickness, so robots meet their inner faces half
/// of it further in (walls()). All geometry questions (inside, distance to walls and patches, floor
/// colour) are answered here, for physics, sensors and features alike.
class Arena {
public:
    /// Side of one wall block (m), LED spacing along a block and LED height (docs/model.md, "Arena").
    static constexpr double kBlockLength = 0.25;
    static constexpr double kLedOffset = 0.0625;
    static constexpr double kLedHeight = 0.067;
    /// Wall LEDs stand this far in front of their block's inner face (argos3-arena: 7.5 mm from the centre
    /// of a 1-cm block).
    static constexpr double kLedInset = 0.0025;
    /// The paper's walls are boxes 1 cm thick on the hexagon of side 1 m (the reference's arena): their
    /// inner faces are 0.861 m from the centre.
    static constexpr double kPaperWallThickness = 0.01;

    /// The paper's arena (docs/model.md, "Arena"): hexagon of side 1 m with vertices at (+-1, 0),
    /// white disc r = 0.65 m, black triangles at x >= 0.5 and x <= -0.5, four green blocks at the right
    /// vertex and the other twenty red before 60 s and blue after.
    static Arena paperHexagon();
    /// Its walls alone (counter-clockwise from (1, 0)) and blocks per wall, for arenas with other floors
    /// or schedules on the same hexagon.
    static std::vector<Vec2> paperHexagonVertices();
    static constexpr int kPaperBlocksPerWall = 4;
    /// Indices of the four blocks nearest the vertex (1, 0) of paperHexagon().
    static std::vector<int> paperGreenBlocks();

    /// vertices: the walls' centre line, a convex polygon, counter-clockwise; blocksPerWall blocks of equal
    /// length per wall, wallThickness metres thick. Later patches paint over earlier ones; the floor
    /// elsewhere has backgroundGrey.
    Arena(std::vector<Vec2> vertices, int blocksPerWall, std::vector<FloorPatch> patches,
          WallSchedule schedule, double backgroundGrey = FloorPatch::kGray, double wallThickness = 0.0);

    /// The walls' centre line (blocks, drawing, area).
    const std::vector<Vec2>& vertices() const { return vertices_; }
    /// The corners of the walls' inner faces: the room robots move in.
    const std::vector<Vec2>& innerVertices() const { return innerVertices_; }
    double wallThickness() const { return wallThickness_; }
    /// The inner faces, one per wall.
    const std::vector<Wall>& walls() const { return walls_; }
    /// Blocks in wall order: wall w holds blocks [w * blocksPerWall(), (w + 1) * blocksPerWall()).
    const std::vector<WallBlock>& blocks() const { return blocks_; }
    int blocksPerWall() const { return blocksPerWall_; }
    /// The LEDs of wall w's blocks, in order along the wall.
    const std::vector<WallLed>& wallLeds(int w) const { return wallLeds_[static_cast<std::size_t>(w)]; }
    const std::vector<FloorPatch>& patches() const { return patches_; }
    const WallSchedule& schedule() const { return schedule_; }
    void setSchedule(WallSchedule s) { schedule_ = std::move(s); }
    /// New floor patches. With `cacheFloor` the floor grid is built again (what a simulation reads the ground
    /// through); without, there is none and floorGrey() asks the patches, with the same answers: for an
    /// editor that changes the floor at every mouse move and never reads the ground.
    void setPatches(std::vector<FloorPatch> patches, bool cacheFloor = true);
    double backgroundGrey() const { return backgroundGrey_; }

    /// Area inside the centre line, square metres (the paper's 2.60 m^2).
    double area() const;
    /// Smallest signed distance from p to the walls' inner faces (m): positive inside the arena.
    double signedDistanceToWalls(Vec2 p) const;
    /// True when p is inside with at least `margin` metres to every wall's inner face.
    bool contains(Vec2 p, double margin = 0.0) const { return signedDistanceToWalls(p) >= margin; }
    /// Smallest signed distance from p to the walls' centre line: the arena as drawn, which is what
    /// demonstrated positions are checked against (hand-placed robots stand up to the walls).
    double signedDistanceToOutline(Vec2 p) const { return signedDistanceToWalls(p) + 0.5 * wallThickness_; }
    /// p moved inwards, wall by wall, until it is at least `clearance` from every inner face (a few passes
    /// settle the corners).
    Vec2 pushedInside(Vec2 p, double clearance) const;
    /// Grey level of the floor at p, as the ground sensor reads it (0 black, 0.5 gray, 1 white).
    double floorGrey(Vec2 p) const {
        const double g = floorGrid_.lookup(p);
        return g >= 0.0 ? g : floorGreyExact(p);
    }
    /// The same from the patches alone (no cache).
    double floorGreyExact(Vec2 p) const;
    /// Distance from p to patch i (0 inside).
    double distanceToPatch(int i, Vec2 p) const { return patches_[static_cast<std::size_t>(i)].distance(p); }

    /// Axis-aligned bounding box.
    Vec2 lowerCorner() const { return lower_; }
    Vec2 upperCorner() const { return upper_; }

private:
    std::vector<Vec2> vertices_;
    std::vector<Vec2> innerVertices_;
    std::vector<Wall> walls_;
    std::vector<WallBlock> blocks_;
    std::vector<std::vector<WallLed>> wallLeds_; // per wall
    std::vector<FloorPatch> patches_;
    WallSchedule schedule_;
    double backgroundGrey_ = FloorPatch::kGray;
    double wallThickness_ = 0.0;
    int blocksPerWall_ = 0;
    FloorGrid floorGrid_;
    Vec2 lower_, upper_;
};

} // namespace dtf::sim
