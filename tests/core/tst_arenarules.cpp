// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// What the arena editor stands on, without Qt: the rules of a valid mission (patches inside the arena and of
// some area, start regions that hold the robots, sub-missions in order) as the mission file's reader and the
// editor both apply them, the patch edits of the handles, the wall painting, and the rectangle of format 1.1.
#include "core/mission/MissionFile.h"
#include "core/mission/MissionRules.h"
#include "core/mission/PatchEdits.h"
#include "core/mission/WallPainting.h"
#include "tests/ShippedMissions.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace dtf;
using nlohmann::json;
using sim::FloorPatch;
using sim::Vec2;

namespace {
const sim::Arena& paper() {
    static const sim::Arena a = core::Mission::blank().arena();
    return a;
}

std::string problemOf(const FloorPatch& p) {
    const auto b = core::patchBreach(paper(), p);
    return b ? b->problem : std::string();
}

/// The message the mission file's reader gives for `m` as written, or "" when it reads.
std::string readerSays(const json& j) {
    try {
        core::MissionFile::fromJson(j, "edited.json");
        return {};
    } catch (const core::MissionFileError& e) {
        return e.what();
    }
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}
} // namespace

class TestArenaRules : public QObject {
    Q_OBJECT

private slots:
    void patchesMustLieInsideTheArenaAndHaveAnArea() {
        // The paper's patches keep the rules (its triangles end on the hexagon's vertices).
        const sim::Arena hexagon = sim::Arena::paperHexagon();
        for (const FloorPatch& p : hexagon.patches()) {
            QVERIFY2(problemOf(p).empty(), problemOf(p).c_str());
        }
        // A disc whose rim crosses the wall by 10 cm; a vertex 20 cm beyond the right vertex (1, 0) of the
        // hexagon is 20 cos 30° = 17.3 cm beyond the two walls that meet there.
        const std::string rim = problemOf(FloorPatch::disc("d", {0.0, 0.0}, 0.866 + 0.1, 1.0));
        QVERIFY2(contains(rim, "reaches outside the arena") && contains(rim, "10.0 cm"), rim.c_str());
        const std::string vertex =
            problemOf(FloorPatch::polygon("p", {{0.0, 0.0}, {1.2, 0.0}, {0.0, 0.3}}, 0.0));
        QVERIFY2(contains(vertex, "vertex 2 at (1.200, 0.000) m is 17.3 cm beyond the wall"), vertex.c_str());
        const std::string corner = problemOf(FloorPatch::rectangle("r", {0.8, -0.1}, {0.3, 0.1}, 0.0, 0.0));
        QVERIFY2(contains(corner, "corner 2 at (0.950, -0.150) m is 3.2 cm beyond the wall"), corner.c_str());
        // Of next to no area: a disc of 5 mm, a flat triangle; a bow tie crosses itself.
        QVERIFY(contains(problemOf(FloorPatch::disc("d", {0.0, 0.0}, 0.005, 1.0)), "next to no area"));
        QVERIFY(contains(problemOf(FloorPatch::polygon("p", {{0, 0}, {0.5, 0}, {1e-5, 1e-5}}, 0.0)),
                         "next to no area"));
        const std::string bowTie =
            problemOf(FloorPatch::polygon("p", {{0, 0}, {0.4, 0.4}, {0.4, 0}, {0, 0.4}}, 0.0));
        QVERIFY2(contains(bowTie, "crosses itself"), bowTie.c_str());
        QVERIFY(contains(problemOf(FloorPatch::polygon("p", {{0, 0}, {0, 0}, {0.3, 0.3}, {0.3, 0}}, 0.0)),
                         "vertex 1 lies on vertex 2"));
        QVERIFY(contains(problemOf(FloorPatch::halfPlane("h", {1.0, 0.0}, 1.5, 0.0)), "covers none of it"));
        QVERIFY(problemOf(FloorPatch::halfPlane("h", {1.0, 0.0}, 0.5, 0.0)).empty());
    }

    void theReaderRefusesWhatTheEditorRefusesInTheSameWords() {
        json j = core::MissionFile::toJson(core::MissionFile::load(test::shipped("AB")));
        j["arena"]["floor"][0]["radius"] = 0.966;
        const std::string said = readerSays(j);
        const std::string rule = problemOf(FloorPatch::disc("white disc", {0, 0}, 0.966, 1.0));
        QVERIFY2(contains(said, "edited.json: /arena/floor/0: " + rule), said.c_str());

        json start = core::MissionFile::toJson(core::MissionFile::load(test::shipped("AB")));
        start["start"] = {{"kind", "region"},
                          {"region", {{"kind", "disc"}, {"centre", {0, 0}}, {"radius", 0.1}}}};
        const std::string small = readerSays(start);
        QVERIFY2(contains(small, "/start/region: cannot hold the 20 robots"), small.c_str());
        const auto breach = core::startBreach(
            paper(), sim::StartDistribution::uniformIn(FloorPatch::disc({}, {0, 0}, 0.1, 1.0)));
        QVERIFY(breach && contains(small, breach->problem));
        // A disc that holds them is fine.
        QVERIFY(!core::startBreach(
            paper(), sim::StartDistribution::uniformIn(FloorPatch::disc({}, {-0.3, -0.55}, 0.25, 1))));
    }

    void subMissionsKeepTheirOrder() {
        core::Mission m = core::Mission::blank();
        QVERIFY(!core::subMissionsBreach(m));
        m.subMissions[0].end = 130.0;
        auto b = core::subMissionsBreach(m);
        QVERIFY(b && b->first == 0 && b->second.field == "end" &&
                contains(b->second.problem, "after the end"));
        m.subMissions[0].end = 60.0;
        m.subMissions[0].label =
            m.subMissions[1].label; // a copy: GCC 12 warns (falsely) on assigning a literal here
        b = core::subMissionsBreach(m);
        QVERIFY(b && b->second.field == "label" && contains(b->second.problem, "a later sub-mission"));
        QCOMPARE(core::patchTitle(core::MissionFile::load(test::shipped("AB")).floor, 2),
                 std::string("patch 3 (left triangle)"));
    }

    void handlesEditPatches() {
        const FloorPatch r = FloorPatch::rectangle("r", {0.1, 0.2}, {0.4, 0.2}, 0.3, 0.25);
        // A corner dragged: the opposite corner stays, the angle too.
        const FloorPatch bigger = core::withCorner(r, 2, r.vertices()[2] + Vec2{0.05, 0.05});
        QVERIFY((bigger.vertices()[0] - r.vertices()[0]).length() < 1e-12);
        QCOMPARE(bigger.angle(), 0.3);
        QVERIFY(bigger.isRectangle() && bigger.grey() == 0.25 && bigger.name() == "r");
        const FloorPatch turned = core::withAngle(r, -0.5);
        QVERIFY((turned.centre() - r.centre()).length() < 1e-12 && turned.angle() == -0.5);
        // A vertex moved turns a rectangle into a polygon; vertices added and removed.
        const FloorPatch skew = core::withVertex(r, 1, r.vertices()[1] + Vec2{0.1, 0.0});
        QVERIFY(!skew.isRectangle() && skew.vertices().size() == 4);
        QCOMPARE(core::withVertexAfter(skew, 1, {0.5, 0.3}).vertices().size(), std::size_t{5});
        QCOMPARE(core::withoutVertex(skew, 0).vertices().size(), std::size_t{3});
        // A disc dragged into the wall stops at it, and says why.
        const FloorPatch d = FloorPatch::disc("d", {0.0, 0.0}, 0.3, 1.0);
        const core::PatchEdit e = core::farthestAllowed(paper(), d, [&](double t) {
            return core::movedPatch(d, Vec2{2.0, 0.0} * t);
        });
        QVERIFY2(contains(e.reason, "reaches outside the arena"), e.reason.c_str());
        // It touches the wall from (1, 0) to (0.5, 0.866): 0.866 (1 - x) = 0.3 at x = 0.6536 m.
        const double touching = 1.0 - 0.3 / (std::sqrt(3.0) / 2.0);
        QVERIFY2(std::abs(e.patch.centre().x - touching) < 1e-4, std::to_string(e.patch.centre().x).c_str());
        QVERIFY(!core::patchBreach(paper(), e.patch));
        const core::PatchEdit small =
            core::farthestAllowed(paper(), d, [&](double t) { return core::withRadius(d, 0.3 - 0.299 * t); });
        QVERIFY2(contains(small.reason, "next to no area"), small.reason.c_str());
        // The least disc of 1 cm²: r = sqrt(1e-4 / pi) = 5.64 mm.
        QVERIFY2(std::abs(small.patch.radius() - std::sqrt(1e-4 / M_PI)) < 1e-5,
                 std::to_string(small.patch.radius()).c_str());
    }

    void wallsArePaintedFromATimeOn() {
        const core::WallEvents paper = core::Mission::paperWalls(120.0);
        QCOMPARE(core::wallChangeTimes(paper), (std::vector<double>{0.0, 60.0}));
        // Blocks 9 to 16 blue from 40 s: blue at 40 and after, whatever came later for them; the rest as
        // before.
        const core::WallEvents painted =
            core::paintedWalls(paper, {8, 9, 10, 11, 12, 13, 14, 15}, 40.0, sim::Colour::Blue, 24);
        for (double t : {0.0, 39.9, 40.0, 59.9, 60.0, 119.9}) {
            const auto before = core::wallColoursAt(paper, t, 24);
            const auto after = core::wallColoursAt(painted, t, 24);
            for (int b = 0; b < 24; ++b) {
                const bool ours = b >= 8 && b <= 15 && t >= 40.0;
                QCOMPARE(after[static_cast<std::size_t>(b)],
                         ours ? sim::Colour::Blue : before[static_cast<std::size_t>(b)]);
            }
        }
        // In the fewest events: the eight blocks at 40 s, and the paper's own schedule as it is.
        QCOMPARE(std::count_if(painted.begin(), painted.end(), [](const auto& e) { return e.time == 40.0; }),
                 8);
        QVERIFY(core::tidiedWalls(paper, 24) == paper);
        // Tidied, a schedule of one event per block says the same at every step.
        core::WallEvents spelled;
        for (int b = 0; b < 24; ++b) {
            spelled.push_back({0.0, b, b < 3 ? sim::Colour::Green : sim::Colour::Red});
        }
        spelled.push_back({10.0, 5, sim::Colour::Red}); // no change
        spelled.push_back({20.0, 5, sim::Colour::Blue});
        const core::WallEvents tidy = core::tidiedWalls(spelled, 24);
        QCOMPARE(tidy.size(), std::size_t{5}); // all red, three green at 0 s; block 6 blue at 20 s
        QCOMPARE(core::wallChangeTimes(tidy), (std::vector<double>{0.0, 20.0}));
        for (int step = 0; step < 300; ++step) {
            QCOMPARE(core::wallColoursAt(tidy, 0.1 * step, 24), core::wallColoursAt(spelled, 0.1 * step, 24));
        }
        // In time order, so the file reads in order.
        QVERIFY(std::is_sorted(painted.begin(), painted.end(),
                               [](const auto& a, const auto& b) { return a.time < b.time; }));
        // Every block: one event.
        std::vector<int> all(24);
        std::iota(all.begin(), all.end(), 0);
        const core::WallEvents red = core::paintedWalls(paper, all, 30.0, sim::Colour::Red, 24);
        QCOMPARE(red.back().block, sim::WallSchedule::kAllBlocks);
        QCOMPARE(core::wallChangeTimes(red), (std::vector<double>{0.0, 30.0}));
        // The cue moved: every event at 60 s now at 40 s.
        const core::WallEvents moved = core::movedWallChange(paper, 60.0, 40.0);
        QCOMPARE(core::wallChangeTimes(moved), (std::vector<double>{0.0, 40.0}));
        QCOMPARE(core::wallColoursAt(moved, 40.0, 24), core::wallColoursAt(paper, 60.0, 24));
    }

    void rectanglesAreFormatOneOneAndNothingElseIs() {
        core::Mission m = core::Mission::blank();
        QVERIFY(core::MissionFile::toJson(m)["version"] == "1.0");
        m.floor.push_back(FloorPatch::rectangle("stripe", {0.1, 0.5}, {0.8, 0.08}, -0.2, 0.0));
        const json j = core::MissionFile::toJson(m);
        QVERIFY(j["version"] == "1.1");
        QVERIFY(j["arena"]["floor"][0]["kind"] == "rectangle");
        const core::Mission back = core::MissionFile::fromJson(j, "stripe.json");
        QVERIFY(back.floor[0] == m.floor[0]);
        QVERIFY(core::MissionFile::toJson(back) == j);
        // A start region may be a rectangle too.
        core::Mission s = core::Mission::blank();
        s.start = sim::StartDistribution::uniformIn(FloorPatch::rectangle({}, {0, 0}, {0.6, 0.6}, 0.4, 1.0));
        QVERIFY(core::MissionFile::toJson(s)["version"] == "1.1");
        QVERIFY(core::MissionFile::fromJson(core::MissionFile::toJson(s), "s.json").start == s.start);
        // A rectangle of no width is refused where it is.
        json bad = j;
        bad["arena"]["floor"][0]["size"] = {0.0, 0.1};
        QVERIFY(contains(readerSays(bad),
                         "/arena/floor/0/size: a rectangle's width and height must be positive"));
    }
};

QTEST_APPLESS_MAIN(TestArenaRules)
#include "tst_arenarules.moc"
