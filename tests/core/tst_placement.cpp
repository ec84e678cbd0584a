// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The placement rules a demonstration editor enforces (Qt-free): a robot dropped
// onto another or outside the arena lands at the nearest allowed place and says why; a group drag stops as
// a whole; mirror images and scattering in a drawn region keep every robot allowed.
#include "core/mission/RobotPlacement.h"

#include <QTest>

using namespace dtf;
using sim::Vec2;

namespace {
std::vector<Vec2> swarm(std::uint64_t seed) {
    dtf::base::RandomGenerator rng(seed);
    core::Region everywhere;
    everywhere.radius = 1.0;
    return core::scattered(sim::Arena::paperHexagon(), everywhere, 20, rng);
}
} // namespace

class TestPlacement : public QObject {
    Q_OBJECT

private slots:
    void allowedDropStaysPut();
    void dropOntoAnotherRobotIsMovedOff();
    void dropOutsideIsPulledIn();
    void groupDragStopsAsAWhole();
    void mirrorKeepsRobotsAllowed();
    void scatterInARegion();
};

void TestPlacement::allowedDropStaysPut() {
    const sim::Arena arena = sim::Arena::paperHexagon();
    const std::vector<Vec2> robots{{0.0, 0.0}, {0.3, 0.0}};
    const core::Placement p = core::placeRobot(arena, robots, 1, {0.2, 0.1});
    QCOMPARE(p.position, (Vec2{0.2, 0.1}));
    QVERIFY(p.reason.empty());
}

void TestPlacement::dropOntoAnotherRobotIsMovedOff() {
    const sim::Arena arena = sim::Arena::paperHexagon();
    const std::vector<Vec2> robots{{0.0, 0.0}, {0.3, 0.0}};
    const core::Placement p = core::placeRobot(arena, robots, 1, {0.02, 0.0}); // 2 cm from robot 1's centre
    QVERIFY2(p.reason.find("onto robot 1") != std::string::npos, p.reason.c_str());
    const double d = (p.position - robots[0]).length();
    QVERIFY(d >= 0.07 - 1e-9);
    QVERIFY(d < 0.0701);                                      // the nearest free place: just touching
    QVERIFY((p.position - Vec2{0.02, 0.0}).length() < 0.051); // and straight out from where it was dropped
}

void TestPlacement::dropOutsideIsPulledIn() {
    const sim::Arena arena = sim::Arena::paperHexagon();
    const std::vector<Vec2> robots{{0.0, 0.0}, {0.3, 0.0}};
    for (const Vec2 wanted : {Vec2{1.5, 0.0}, Vec2{0.0, 0.95}, Vec2{-0.4, -0.9}}) {
        const core::Placement p = core::placeRobot(arena, robots, 1, wanted);
        QVERIFY2(p.reason.find("outside the arena") != std::string::npos, p.reason.c_str());
        QVERIFY(arena.signedDistanceToWalls(p.position) >= sim::epuck::kBodyRadius - 1e-9);
        QVERIFY(arena.signedDistanceToWalls(p.position) < sim::epuck::kBodyRadius + 0.01);
    }
}

void TestPlacement::groupDragStopsAsAWhole() {
    const sim::Arena arena = sim::Arena::paperHexagon();
    std::vector<Vec2> robots{{0.0, 0.0}, {0.1, 0.0}, {-0.5, 0.0}};
    // Robots 1 and 2 dragged 1 m to the right: robot 2 meets the right vertex region first; both stop.
    const core::GroupMove m = core::moveRobots(arena, robots, {0, 1}, {1.0, 0.0});
    QVERIFY2(m.reason.find("stopped") != std::string::npos, m.reason.c_str());
    QVERIFY(core::placementProblem(arena, m.robots).empty());
    QCOMPARE(m.robots[1].x - m.robots[0].x, 0.1); // moved together
    QVERIFY(m.robots[1].x > 0.8);                 // as far as the wall allows, within a 64th
    QCOMPARE(m.robots[2], robots[2]);             // the others stay
    // A free move goes all the way.
    const core::GroupMove free = core::moveRobots(arena, robots, {2}, {0.0, 0.2});
    QVERIFY(free.reason.empty());
    QCOMPARE(free.robots[2], (Vec2{-0.5, 0.2}));
}

void TestPlacement::mirrorKeepsRobotsAllowed() {
    const sim::Arena arena = sim::Arena::paperHexagon();
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const std::vector<Vec2> robots = swarm(seed);
        QCOMPARE(robots.size(), std::size_t{20});
        for (const auto axis : {core::MirrorAxis::LeftRight, core::MirrorAxis::UpDown}) {
            const std::vector<Vec2> m = core::mirrored(robots, axis);
            QCOMPARE(m.size(), std::size_t{20});
            QVERIFY2(core::placementProblem(arena, m).empty(), core::placementProblem(arena, m).c_str());
            QVERIFY(core::mirrored(m, axis) == robots);
        }
        QCOMPARE(core::mirrored(robots, core::MirrorAxis::LeftRight)[3].x, -robots[3].x);
    }
}

void TestPlacement::scatterInARegion() {
    const sim::Arena arena = sim::Arena::paperHexagon();
    dtf::base::RandomGenerator rng(3);
    core::Region disc;
    disc.centre = {-0.5, 0.0};
    disc.radius = 0.3;
    const std::vector<Vec2> inDisc = core::scattered(arena, disc, 20, rng);
    QCOMPARE(inDisc.size(), std::size_t{20});
    QVERIFY(core::placementProblem(arena, inDisc).empty());
    for (const Vec2& p : inDisc) {
        QVERIFY(disc.contains(p));
    }
    core::Region triangle;
    triangle.polygon = {{0.5, -0.866}, {1.0, 0.0}, {0.5, 0.866}};
    const std::vector<Vec2> inTriangle = core::scattered(arena, triangle, 20, rng);
    QVERIFY(core::placementProblem(arena, inTriangle).empty());
    for (const Vec2& p : inTriangle) {
        QVERIFY(triangle.contains(p));
    }
    core::Region tiny;
    tiny.radius = 0.05;
    try {
        core::scattered(arena, tiny, 20, rng);
        QFAIL("20 robots in a 5-cm disc");
    } catch (const std::invalid_argument& e) {
        QVERIFY2(std::string(e.what()).find("draw it larger") != std::string::npos, e.what());
    }
    QVERIFY(core::placementProblem(arena, {{0.0, 0.0}, {0.05, 0.0}}).find("overlaps robot 1") !=
            std::string::npos);
}

QTEST_GUILESS_MAIN(TestPlacement)
#include "tst_placement.moc"
