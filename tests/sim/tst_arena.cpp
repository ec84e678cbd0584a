// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's arena: hexagon geometry, wall blocks, floor colours, floor patches, wall schedule and the start
// distribution, against hand-computed values.

#include "SimTestSupport.h"
#include "sim/Simulation.h"
#include "sim/StartDistribution.h"
#include "sim/arena/Arena.h"
#include "sim/arena/FloorPatch.h"
#include "sim/arena/WallSchedule.h"
#include "sim/control/RandomWalkController.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

using namespace dtf::sim;
using dtf::test::kHalfSqrt3;
using dtf::test::kPi;

Q_DECLARE_METATYPE(dtf::sim::Vec2)

class TestArena : public QObject {
    Q_OBJECT

private slots:
    void hexagonVerticesAndArea();
    void wallsPointInwards();
    void wallBlocks();
    void greenBlocksAreNearestTheRightVertex();
    void signedDistanceToWalls_data();
    void signedDistanceToWalls();
    void containsWithMargin();
    void floorColours_data();
    void floorColours();
    void laterPatchesPaintOverEarlierOnes();
    void newPatchesWithAndWithoutTheFloorCache();
    void discPatch();
    void polygonPatch_data();
    void polygonPatch();
    void clockwisePolygonPatch();
    void nonConvexPolygonPatch();
    void halfPlanePatch();
    void invalidPatchesAreRefused();
    void invalidArenasAreRefused();
    void paperWallSchedule();
    void customWallSchedule();
    void startDistributionKeepsClearance();
    void startDistributionRejectsTooManyRobots();
    void fixedStartDistribution();
};

void TestArena::hexagonVerticesAndArea() {
    const Arena arena = Arena::paperHexagon();
    const Vec2 expected[6] = {{1.0, 0.0},  {0.5, kHalfSqrt3},   {-0.5, kHalfSqrt3},
                              {-1.0, 0.0}, {-0.5, -kHalfSqrt3}, {0.5, -kHalfSqrt3}};
    QCOMPARE(arena.vertices().size(), std::size_t{6});
    for (int i = 0; i < 6; ++i) {
        DTF_VERIFY_NEAR(arena.vertices()[i].x, expected[i].x, 1e-15);
        DTF_VERIFY_NEAR(arena.vertices()[i].y, expected[i].y, 1e-15);
    }
    // 3 sqrt(3) / 2 for a regular hexagon of side 1.
    DTF_VERIFY_NEAR(arena.area(), 1.5 * std::sqrt(3.0), 1e-12);
    DTF_VERIFY_NEAR(arena.area(), 2.598, 0.0005);
    DTF_VERIFY_NEAR(arena.lowerCorner().x, -1.0, 1e-15);
    DTF_VERIFY_NEAR(arena.lowerCorner().y, -kHalfSqrt3, 1e-15);
    DTF_VERIFY_NEAR(arena.upperCorner().x, 1.0, 1e-15);
    DTF_VERIFY_NEAR(arena.upperCorner().y, kHalfSqrt3, 1e-15);
    QCOMPARE(arena.patches().size(), std::size_t{3});
    DTF_VERIFY_NEAR(arena.backgroundGrey(), 0.5, 0.0);
}

void TestArena::wallsPointInwards() {
    const Arena arena = Arena::paperHexagon();
    QCOMPARE(arena.walls().size(), std::size_t{6});
    // The walls are 1 cm thick on the centre line (the reference's boxes): the inner faces stand 5 mm
    // inside it, 0.861 m from the centre, and are 1 - 2 x 0.005 tan(30 deg) long.
    DTF_VERIFY_NEAR(arena.wallThickness(), 0.01, 0.0);
    QCOMPARE(arena.innerVertices().size(), std::size_t{6});
    for (std::size_t i = 0; i < 6; ++i) {
        const Wall& w = arena.walls()[i];
        DTF_VERIFY_NEAR((w.b - w.a).length(), 1.0 - 0.01 / std::sqrt(3.0), 1e-12);
        DTF_VERIFY_NEAR(w.inwardNormal.length(), 1.0, 1e-12);
        DTF_VERIFY_NEAR(w.inwardNormal.dot(w.b - w.a), 0.0, 1e-12);
        DTF_VERIFY_NEAR(w.signedDistance({0.0, 0.0}), kHalfSqrt3 - 0.005, 1e-12);
        DTF_VERIFY_NEAR(w.signedDistance({0.0, 0.0}), 0.8610254, 1e-7);
        DTF_VERIFY_NEAR(w.signedDistance(w.a), 0.0, 1e-12);
        DTF_VERIFY_NEAR(w.signedDistance(w.b), 0.0, 1e-12);
        // The inner corners: on the way from the centre to the vertices, 0.861 / cos(30 deg) out.
        DTF_VERIFY_NEAR((arena.innerVertices()[i] - w.a).length(), 0.0, 1e-12);
        DTF_VERIFY_NEAR(w.a.length(), (kHalfSqrt3 - 0.005) / kHalfSqrt3, 1e-12);
        DTF_VERIFY_NEAR(w.a.cross(arena.vertices()[i]), 0.0, 1e-12);
    }
    // A wall of no thickness has its inner face on the centre line.
    const Arena thin(Arena::paperHexagonVertices(), 4, {}, WallSchedule{});
    for (std::size_t i = 0; i < 6; ++i) {
        DTF_VERIFY_NEAR((thin.walls()[i].a - thin.vertices()[i]).length(), 0.0, 0.0);
        DTF_VERIFY_NEAR(thin.walls()[i].signedDistance({0.0, 0.0}), kHalfSqrt3, 1e-12);
    }
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             Arena(Arena::paperHexagonVertices(), 4, {}, WallSchedule{}, 0.5, -0.01));
}

void TestArena::wallBlocks() {
    const Arena arena = Arena::paperHexagon();
    QCOMPARE(arena.blocks().size(), std::size_t{24});
    QCOMPARE(arena.blocksPerWall(), 4);
    for (std::size_t b = 0; b < arena.blocks().size(); ++b) {
        const WallBlock& blk = arena.blocks()[b];
        QCOMPARE(blk.wall, static_cast<int>(b / 4));
        QCOMPARE(blk.position, static_cast<int>(b % 4));
        const Wall& w = arena.walls()[static_cast<std::size_t>(blk.wall)];
        const Vec2 start = arena.vertices()[static_cast<std::size_t>(blk.wall)];
        // Centre on the wall's centre line at 0.125, 0.375, 0.625, 0.875 m from its start vertex.
        DTF_VERIFY_NEAR(w.signedDistance(blk.centre), -0.005, 1e-12);
        DTF_VERIFY_NEAR((blk.centre - start).length(), 0.125 + 0.25 * blk.position, 1e-12);
        // Two LEDs 0.0625 m either side of the centre along the wall, 7.5 mm inwards of the centre line
        // (2.5 mm in front of the inner face), 0.125 m apart.
        for (const Vec2& led : blk.leds) {
            DTF_VERIFY_NEAR(w.signedDistance(led), 0.0025, 1e-12);
            DTF_VERIFY_NEAR((led - blk.centre).length(), std::hypot(0.0625, 0.0075), 1e-12);
        }
        DTF_VERIFY_NEAR((blk.leds[0] - blk.leds[1]).length(), 0.125, 1e-12);
    }
    // Wall 1 is the top flat wall y = sqrt(3)/2 from (0.5, h) to (-0.5, h): block 4 is centred at x = 0.375.
    DTF_VERIFY_NEAR(arena.blocks()[4].centre.x, 0.375, 1e-12);
    DTF_VERIFY_NEAR(arena.blocks()[4].centre.y, kHalfSqrt3, 1e-12);
}

void TestArena::greenBlocksAreNearestTheRightVertex() {
    const Arena arena = Arena::paperHexagon();
    std::vector<int> order(arena.blocks().size());
    std::iota(order.begin(), order.end(), 0);
    const Vec2 vertex{1.0, 0.0};
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        return (arena.blocks()[static_cast<std::size_t>(a)].centre - vertex).length() <
               (arena.blocks()[static_cast<std::size_t>(b)].centre - vertex).length();
    });
    std::vector<int> nearest(order.begin(), order.begin() + 4);
    std::sort(nearest.begin(), nearest.end());
    std::vector<int> green = Arena::paperGreenBlocks();
    std::sort(green.begin(), green.end());
    QCOMPARE(green, nearest);
    QCOMPARE(green, (std::vector<int>{0, 1, 22, 23}));
}

void TestArena::signedDistanceToWalls_data() {
    QTest::addColumn<Vec2>("point");
    QTest::addColumn<double>("expected");
    const double s60 = kHalfSqrt3;
    // Distances to the centre line; the inner faces are 5 mm nearer.
    QTest::newRow("centre") << Vec2{0.0, 0.0} << s60;
    QTest::newRow("0.1 inside the right vertex") << Vec2{0.9, 0.0} << 0.1 * s60;
    QTest::newRow("0.1 outside the right vertex") << Vec2{1.1, 0.0} << -0.1 * s60;
    QTest::newRow("near the top wall") << Vec2{0.0, 0.8} << s60 - 0.8;
    QTest::newRow("within the top wall's thickness") << Vec2{0.0, 0.863} << s60 - 0.863;
    QTest::newRow("beyond the top wall") << Vec2{0.0, 0.9} << s60 - 0.9;
    QTest::newRow("half-way to the left vertex") << Vec2{-0.5, 0.0} << 0.5 * s60;
    QTest::newRow("vertex") << Vec2{0.5, s60} << 0.0;
    QTest::newRow("far outside") << Vec2{0.0, -3.0} << s60 - 3.0;
}

void TestArena::signedDistanceToWalls() {
    QFETCH(Vec2, point);
    QFETCH(double, expected);
    const Arena arena = Arena::paperHexagon();
    DTF_VERIFY_NEAR(arena.signedDistanceToOutline(point), expected, 1e-12);
    DTF_VERIFY_NEAR(arena.signedDistanceToWalls(point), expected - 0.005, 1e-12);
    if (std::abs(expected - 0.005) > 1e-9) { // on the boundary either answer is right
        QCOMPARE(arena.contains(point), expected > 0.005);
    }
    // Pushed inside, a point ends at least the clearance from every inner face, and one already there stays.
    const Vec2 in = arena.pushedInside(point, 0.035);
    QVERIFY(arena.signedDistanceToWalls(in) >= 0.035 - 1e-12);
    if (arena.signedDistanceToWalls(point) >= 0.035) {
        QVERIFY(in == point);
    }
}

void TestArena::containsWithMargin() {
    const Arena arena = Arena::paperHexagon();
    // (0, 0.8) is 0.0610 m from the top wall's inner face.
    QVERIFY(arena.contains({0.0, 0.8}, 0.035));
    QVERIFY(arena.contains({0.0, 0.8}, 0.061));
    QVERIFY(!arena.contains({0.0, 0.8}, 0.062));
    QVERIFY(!arena.contains({0.0, 0.9}, 0.0));
    QVERIFY(!arena.contains({0.995, 0.0}));
    // 0.99 on the x axis: 0.01 sin(60 deg) inside the centre line, 5 mm less to the faces.
    QVERIFY(arena.contains({0.98, 0.0}, 0.0123));
    QVERIFY(!arena.contains({0.98, 0.0}, 0.0124));
}

void TestArena::floorColours_data() {
    QTest::addColumn<Vec2>("point");
    QTest::addColumn<double>("expected");
    QTest::newRow("centre: white disc") << Vec2{0.0, 0.0} << 1.0;
    QTest::newRow("inside the disc") << Vec2{0.3, -0.3} << 1.0;
    QTest::newRow("disc, just left of the right triangle") << Vec2{0.45, 0.3} << 1.0;
    QTest::newRow("gray above the disc") << Vec2{0.0, 0.75} << 0.5;
    QTest::newRow("gray between disc and walls") << Vec2{0.4, -0.6} << 0.5;
    QTest::newRow("left triangle") << Vec2{-0.8, 0.0} << 0.0;
    QTest::newRow("left triangle, off axis") << Vec2{-0.6, 0.5} << 0.0;
    QTest::newRow("right triangle") << Vec2{0.8, 0.0} << 0.0;
    QTest::newRow("right triangle, outside the disc") << Vec2{0.6, 0.35} << 0.0;
    QTest::newRow("disc overlapping the right triangle") << Vec2{0.55, 0.0} << 0.0;
    QTest::newRow("disc overlapping the left triangle") << Vec2{-0.6, -0.1} << 0.0;
}

void TestArena::floorColours() {
    QFETCH(Vec2, point);
    QFETCH(double, expected);
    QCOMPARE(Arena::paperHexagon().floorGrey(point), expected);
}

void TestArena::laterPatchesPaintOverEarlierOnes() {
    std::vector<FloorPatch> patches;
    patches.push_back(FloorPatch::disc("big white", {0.0, 0.0}, 0.5, FloorPatch::kWhite));
    patches.push_back(FloorPatch::disc("small black", {0.0, 0.0}, 0.2, FloorPatch::kBlack));
    const Arena arena({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, 2, patches, WallSchedule{}, 0.25);
    QCOMPARE(arena.floorGrey({0.0, 0.0}), 0.0);
    QCOMPARE(arena.floorGrey({0.3, 0.0}), 1.0);
    QCOMPARE(arena.floorGrey({0.8, 0.8}), 0.25);
    QCOMPARE(arena.blocks().size(), std::size_t{8});
    DTF_VERIFY_NEAR(arena.area(), 4.0, 1e-12);
}

void TestArena::newPatchesWithAndWithoutTheFloorCache() {
    // The paper's floor replaced by a grey stripe and a disc: with the grid built again or without one, the
    // floor reads as the patches say, at every point of a fine lattice (edges included).
    Arena cached = Arena::paperHexagon();
    Arena bare = Arena::paperHexagon();
    const std::vector<FloorPatch> floor = {
        FloorPatch::polygon("stripe", {{-0.6, 0.1}, {0.6, 0.1}, {0.6, 0.17}, {-0.6, 0.17}}, 0.3),
        FloorPatch::disc("disc", {0.31, -0.2}, 0.27, FloorPatch::kWhite)};
    cached.setPatches(floor);
    bare.setPatches(floor, false);
    QCOMPARE(cached.patches().size(), std::size_t{2});
    int onStripe = 0;
    for (double x = -0.99; x < 1.0; x += 0.0117) {
        for (double y = -0.86; y < 0.87; y += 0.0113) {
            const double exact = cached.floorGreyExact({x, y});
            QCOMPARE(cached.floorGrey({x, y}), exact);
            QCOMPARE(bare.floorGrey({x, y}), exact);
            onStripe += exact == 0.3;
        }
    }
    QVERIFY2(onStripe > 500, qPrintable(QString::number(onStripe))); // 1.2 m x 7 cm of 1.3 cm² cells
}

void TestArena::discPatch() {
    const FloorPatch d = FloorPatch::disc("d", {1.0, 2.0}, 0.5, FloorPatch::kBlack);
    QCOMPARE(d.kind(), FloorPatch::Kind::Disc);
    QCOMPARE(d.name(), std::string("d"));
    DTF_VERIFY_NEAR(d.distance({1.0, 2.0}), 0.0, 0.0);
    DTF_VERIFY_NEAR(d.distance({1.0, 2.4}), 0.0, 0.0);
    DTF_VERIFY_NEAR(d.distance({1.0, 3.0}), 0.5, 1e-15);
    DTF_VERIFY_NEAR(d.distance({4.0, 6.0}), 4.5, 1e-15); // 3-4-5 triangle
    QVERIFY(d.contains({1.0, 2.5}));
    QVERIFY(!d.contains({1.0, 2.51}));

    // The paper's white disc (patch 0).
    const Arena arena = Arena::paperHexagon();
    DTF_VERIFY_NEAR(arena.distanceToPatch(0, {0.9, 0.0}), 0.25, 1e-15);
    DTF_VERIFY_NEAR(arena.distanceToPatch(0, {0.0, -0.8}), 0.15, 1e-15);
    DTF_VERIFY_NEAR(arena.distanceToPatch(0, {0.2, 0.1}), 0.0, 0.0);
}

void TestArena::polygonPatch_data() {
    QTest::addColumn<int>("patch");
    QTest::addColumn<Vec2>("point");
    QTest::addColumn<double>("expected");
    // Right triangle (0.5, -h), (1, 0), (0.5, h); left triangle its mirror image.
    QTest::newRow("right: from the centre to x = 0.5") << 1 << Vec2{0.0, 0.0} << 0.5;
    QTest::newRow("right: beyond the vertex (1, 0)") << 1 << Vec2{1.2, 0.0} << 0.2;
    QTest::newRow("right: above the vertex (0.5, h)") << 1 << Vec2{0.5, 1.0} << 1.0 - kHalfSqrt3;
    // Distance to the line through (1, 0) and (0.5, h): n = (sqrt3/2, 1/2), n.p - sqrt3/2.
    QTest::newRow("right: off the slanted edge")
        << 1 << Vec2{0.75, 0.7} << kHalfSqrt3 * 0.75 + 0.5 * 0.7 - kHalfSqrt3;
    QTest::newRow("right: inside") << 1 << Vec2{0.7, 0.1} << 0.0;
    QTest::newRow("left: from the centre") << 2 << Vec2{0.0, 0.3} << 0.5;
    QTest::newRow("left: beyond the vertex (-1, 0)") << 2 << Vec2{-1.3, 0.0} << 0.3;
    QTest::newRow("left: inside") << 2 << Vec2{-0.9, 0.0} << 0.0;
}

void TestArena::polygonPatch() {
    QFETCH(int, patch);
    QFETCH(Vec2, point);
    QFETCH(double, expected);
    const Arena arena = Arena::paperHexagon();
    QCOMPARE(arena.patches()[static_cast<std::size_t>(patch)].kind(), FloorPatch::Kind::Polygon);
    DTF_VERIFY_NEAR(arena.distanceToPatch(patch, point), expected, 1e-12);
    QCOMPARE(arena.patches()[static_cast<std::size_t>(patch)].contains(point), expected == 0.0);
}

void TestArena::clockwisePolygonPatch() {
    // The right triangle given clockwise: same region, same distances.
    const FloorPatch p =
        FloorPatch::polygon("cw", {{0.5, kHalfSqrt3}, {1.0, 0.0}, {0.5, -kHalfSqrt3}}, FloorPatch::kBlack);
    QVERIFY(p.contains({0.7, 0.0}));
    QVERIFY(!p.contains({0.4, 0.0}));
    DTF_VERIFY_NEAR(p.distance({0.0, 0.0}), 0.5, 1e-12);
    DTF_VERIFY_NEAR(p.distance({1.2, 0.0}), 0.2, 1e-12);
    DTF_VERIFY_NEAR(p.distance({0.7, 0.0}), 0.0, 0.0);
}

void TestArena::nonConvexPolygonPatch() {
    // An L: the unit square at (1, 1) is cut out of the 2 x 2 square.
    const FloorPatch l =
        FloorPatch::polygon("L", {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, FloorPatch::kBlack);
    QVERIFY(l.contains({0.5, 0.5}));
    QVERIFY(l.contains({1.5, 0.5}));
    QVERIFY(l.contains({0.5, 1.5}));
    QVERIFY(!l.contains({1.5, 1.5}));
    QVERIFY(l.contains({1.0, 1.5})); // on an edge
    DTF_VERIFY_NEAR(l.distance({0.5, 0.5}), 0.0, 0.0);
    DTF_VERIFY_NEAR(l.distance({1.5, 1.5}), 0.5, 1e-12);
    DTF_VERIFY_NEAR(l.distance({1.25, 1.75}), 0.25, 1e-12);
    DTF_VERIFY_NEAR(l.distance({3.0, 0.0}), 1.0, 1e-12);
    DTF_VERIFY_NEAR(l.distance({3.0, 4.0}), std::sqrt(8.0), 1e-12); // to the vertex (1, 2)
}

void TestArena::halfPlanePatch() {
    // normal (0, 2), offset 1: the points with y >= 0.5.
    const FloorPatch h = FloorPatch::halfPlane("top", {0.0, 2.0}, 1.0, FloorPatch::kWhite);
    QCOMPARE(h.kind(), FloorPatch::Kind::HalfPlane);
    DTF_VERIFY_NEAR(h.normal().x, 0.0, 0.0);
    DTF_VERIFY_NEAR(h.normal().y, 1.0, 0.0);
    DTF_VERIFY_NEAR(h.offset(), 0.5, 0.0);
    DTF_VERIFY_NEAR(h.distance({0.0, 0.0}), 0.5, 1e-15);
    DTF_VERIFY_NEAR(h.distance({3.0, 0.7}), 0.0, 0.0);
    DTF_VERIFY_NEAR(h.distance({-7.0, -1.0}), 1.5, 1e-15);
    QVERIFY(h.contains({0.0, 0.5}));
    QVERIFY(!h.contains({0.0, 0.49}));

    // normal (1, 1), offset 2: x + y >= 2, the line at sqrt(2) from the origin.
    const FloorPatch d = FloorPatch::halfPlane("diagonal", {1.0, 1.0}, 2.0, FloorPatch::kBlack);
    DTF_VERIFY_NEAR(d.offset(), std::sqrt(2.0), 1e-15);
    DTF_VERIFY_NEAR(d.distance({0.0, 0.0}), std::sqrt(2.0), 1e-15);
    DTF_VERIFY_NEAR(d.distance({1.5, 1.5}), 0.0, 0.0);
    DTF_VERIFY_NEAR(d.distance({-1.0, -1.0}), 2.0 * std::sqrt(2.0), 1e-12);
    QVERIFY(!d.contains({0.9, 0.9}));
}

void TestArena::invalidPatchesAreRefused() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, FloorPatch::disc("d", {0, 0}, 0.0, 0.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, FloorPatch::disc("d", {0, 0}, -1.0, 0.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, FloorPatch::polygon("p", {{0, 0}, {1, 0}}, 0.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, FloorPatch::halfPlane("h", {0, 0}, 1.0, 0.0));
}

void TestArena::invalidArenasAreRefused() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Arena({{0, 0}, {1, 0}}, 4, {}, WallSchedule{}));
    // Clockwise.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             Arena({{0, 0}, {0, 1}, {1, 1}, {1, 0}}, 4, {}, WallSchedule{}));
    // Not convex.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             Arena({{0, 0}, {2, 0}, {2, 2}, {1, 0.5}, {0, 2}}, 4, {}, WallSchedule{}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Arena({{0, 0}, {1, 0}, {1, 1}}, -1, {}, WallSchedule{}));
}

void TestArena::paperWallSchedule() {
    const Arena arena = Arena::paperHexagon();
    const std::vector<int> green = Arena::paperGreenBlocks();
    std::vector<Colour> colours(arena.blocks().size());
    const auto isGreen = [&](int b) { return std::find(green.begin(), green.end(), b) != green.end(); };
    struct Case {
        double time;
        Colour others;
    };
    for (const Case c : {Case{0.0, Colour::Red}, Case{30.0, Colour::Red}, Case{59.9, Colour::Red},
                         Case{60.0, Colour::Blue}, Case{60.1, Colour::Blue}, Case{120.0, Colour::Blue}}) {
        arena.schedule().coloursAt(c.time, colours.data(), static_cast<int>(colours.size()));
        for (int b = 0; b < static_cast<int>(colours.size()); ++b) {
            QCOMPARE(colours[static_cast<std::size_t>(b)], isGreen(b) ? Colour::Green : c.others);
        }
    }
}

void TestArena::customWallSchedule() {
    // Events at the same time apply in the order given; the constructor sorts by time, stably.
    const WallSchedule s({{10.0, WallSchedule::kAllBlocks, Colour::Blue},
                          {5.0, WallSchedule::kAllBlocks, Colour::Red},
                          {5.0, 2, Colour::Green},
                          {10.0, 1, Colour::Yellow}});
    Colour c[4];
    s.coloursAt(4.9, c, 4);
    QCOMPARE(c[0], Colour::Off); // before the first event
    QCOMPARE(c[3], Colour::Off);
    s.coloursAt(5.0, c, 4);
    QCOMPARE(c[0], Colour::Red);
    QCOMPARE(c[2], Colour::Green);
    s.coloursAt(10.0, c, 4);
    QCOMPARE(c[0], Colour::Blue);
    QCOMPARE(c[1], Colour::Yellow);
    QCOMPARE(c[2], Colour::Blue);
}

void TestArena::startDistributionKeepsClearance() {
    const Arena arena = Arena::paperHexagon();
    const StartDistribution start; // uniform, 1 cm
    QCOMPARE(start.clearance(), 0.01);
    QVERIFY(!start.isFixed());
    double closestWall = 1.0;
    double closestPair = 1.0;
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
        dtf::base::RandomGenerator rng(seed);
        const std::vector<Pose> poses = start.draw(arena, 20, epuck::kBodyRadius, rng);
        QCOMPARE(poses.size(), std::size_t{20});
        for (std::size_t i = 0; i < poses.size(); ++i) {
            closestWall = std::min(closestWall, arena.signedDistanceToWalls(poses[i].position));
            QVERIFY(poses[i].heading >= -kPi && poses[i].heading < kPi);
            for (std::size_t j = 0; j < i; ++j) {
                closestPair = std::min(closestPair, (poses[i].position - poses[j].position).length());
            }
        }
    }
    // Centres at least radius + 1 cm from the walls and two radii + 1 cm apart.
    QVERIFY2(closestWall >= 0.045, qPrintable(QString::number(closestWall)));
    QVERIFY2(closestPair >= 0.08, qPrintable(QString::number(closestPair)));

    // The same seed gives the same poses; another seed others.
    dtf::base::RandomGenerator a(7), b(7), c(8);
    QVERIFY(start.draw(arena, 20, epuck::kBodyRadius, a) == start.draw(arena, 20, epuck::kBodyRadius, b));
    dtf::base::RandomGenerator a2(7);
    QVERIFY(start.draw(arena, 20, epuck::kBodyRadius, a2) != start.draw(arena, 20, epuck::kBodyRadius, c));
}

void TestArena::startDistributionRejectsTooManyRobots() {
    const Arena arena = Arena::paperHexagon();
    dtf::base::RandomGenerator rng(1);
    try {
        (void)StartDistribution{}.draw(arena, 5000, epuck::kBodyRadius, rng);
        QFAIL("5000 robots were placed");
    } catch (const std::invalid_argument& e) {
        QVERIFY2(std::string(e.what()).find("5000") != std::string::npos, e.what());
    }
    SimulationSettings settings;
    settings.robotCount = 5000;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             (void)Simulation(arena, settings, RandomWalkController::factory()));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)StartDistribution{}.draw(arena, -1, 0.035, rng));
    // The packing bound itself: well below 5000, well above 20.
    const int capacity = StartDistribution::capacity(arena, epuck::kBodyRadius, 0.01);
    QVERIFY2(capacity > 100 && capacity < 1000, qPrintable(QString::number(capacity)));
}

void TestArena::fixedStartDistribution() {
    const Arena arena = Arena::paperHexagon();
    dtf::base::RandomGenerator rng(1);
    const std::vector<Pose> poses = {{{0.0, 0.0}, 0.5}, {{0.2, 0.0}, -1.0}};
    const StartDistribution fixed = StartDistribution::fixed(poses);
    QVERIFY(fixed.isFixed());
    QVERIFY(fixed.draw(arena, 2, epuck::kBodyRadius, rng) == poses);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)fixed.draw(arena, 3, epuck::kBodyRadius, rng));
    const StartDistribution outside = StartDistribution::fixed({{{0.0, 0.85}, 0.0}});
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)outside.draw(arena, 1, epuck::kBodyRadius, rng));
    const StartDistribution overlapping = StartDistribution::fixed({{{0.0, 0.0}, 0.0}, {{0.05, 0.0}, 0.0}});
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             (void)overlapping.draw(arena, 2, epuck::kBodyRadius, rng));
}

QTEST_GUILESS_MAIN(TestArena)
#include "tst_arena.moc"
