// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
//
// dtf-make-example-mission FILE: the maintainer's tool that made missions/examples/WG.json (not installed).
// The mission is made only with the desktop program's editor, as a user would make it, and saved by it: the
// real window (offscreen) starts a new mission, and every edit goes through the editor's own functions (those
// its buttons, lists and drawing tools call), each one undo step on the document. No JSON is written by hand.
//
// The mission: a small white disc off-centre, a dark grey rectangle, a black stripe turned by 0.2 rad and a
// black triangle; the robots start in a disc in the lower-left corner; sub-mission W (aggregate on the
// white disc) ends at 40 s, when the blocks of the two left walls turn blue (the cue, dragged from the
// paper's 60 s on the timeline, on a subset of the walls), and sub-mission G (aggregate on the grey patch)
// ends at 120 s. Five demonstrations each, scattered by the editor in a region drawn on the patch.
#include "core/mission/PatchEdits.h"
#include "ui/MainWindow.h"
#include "ui/document/MissionDocument.h"
#include "ui/editor/ArenaPanel.h"
#include "ui/editor/ArenaScene.h"
#include "ui/editor/DemonstrationEditor.h"

#include <QApplication>
#include <QStandardPaths>

#include <cstdio>
#include <set>

using namespace dtf;

namespace {
core::Region disc(sim::Vec2 centre, double radius) {
    core::Region r;
    r.centre = centre;
    r.radius = radius;
    return r;
}

core::Region polygon(std::vector<sim::Vec2> corners) {
    core::Region r;
    r.polygon = std::move(corners);
    return r;
}

/// Five demonstrations of sub-mission `sub` scattered in `region`, then the new mission's first one (the
/// grid at the centre) removed.
void demonstrate(ui::DemonstrationEditor* editor, int sub, const core::Region& region) {
    editor->setCurrent(sub, 0);
    for (int d = 0; d < 5; ++d) {
        editor->addEmptyDemonstration();
        editor->scatterIn(region);
    }
    editor->setCurrent(sub, 0);
    editor->removeDemonstration();
}
} // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("dtf-studio"));
    QApplication::setApplicationName(QStringLiteral("DTF Studio example mission"));
    QStandardPaths::setTestModeEnabled(true); // none of the user's settings or recovery files
    if (argc != 2) {
        std::fprintf(stderr, "usage: dtf-make-example-mission FILE\n");
        return 2;
    }
    ui::MainWindow window(QStringLiteral(DTF_BUNDLED_MISSIONS));
    bool refused = false;
    window.setPrompts(
        [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Discard; },
        [&refused](const QString& title, const QString& text) {
            std::fprintf(stderr, "%s: %s\n", qPrintable(title), qPrintable(text));
            refused = true;
        });
    window.resize(1280, 820);
    window.show();
    ui::DemonstrationEditor* editor = window.editor();
    QObject::connect(editor, &ui::DemonstrationEditor::statusMessage, [](const QString& text, int) {
        if (!text.isEmpty()) {
            std::fprintf(stderr, "%s\n", qPrintable(text));
        }
    });
    window.newMission(); // File > New mission: the hexagon, an empty floor, the paper's walls; Arena mode
    ui::ArenaPanel* arena = editor->arenaPanel();
    ui::MissionDocument* doc = window.document();
    bool ok = true;
    arena->renameMission(
        QStringLiteral("WG"),
        QStringLiteral("A mission of one's own: aggregate on the small white disc; when the two "
                       "left walls turn blue at 40 s, aggregate on the dark grey patch"));
    // The floor: four patches, drawn and then named, coloured and turned.
    using Kind = ui::ArenaPanel::PatchKind;
    ok = arena->addPatch(disc({-0.45, 0.1}, 0.3), Kind::Disc) && ok;
    ok = arena->renamePatch(0, QStringLiteral("white disc")) && ok;
    ok = arena->addPatch(polygon({{0.0, -0.65}, {0.55, -0.65}, {0.55, -0.27}, {0.0, -0.27}}),
                         Kind::Rectangle) &&
         ok;
    ok = arena->renamePatch(1, QStringLiteral("grey patch")) && arena->setPatchGrey(1, 0.25) && ok;
    ok = arena->addPatch(polygon({{-0.25, 0.46}, {0.55, 0.46}, {0.55, 0.54}, {-0.25, 0.54}}),
                         Kind::Rectangle) &&
         ok;
    ok = arena->renamePatch(2, QStringLiteral("black stripe")) && arena->setPatchGrey(2, 0.0) && ok;
    ok = arena->reshapePatch(2, core::withAngle(doc->mission().floor[2], -0.2),
                             QStringLiteral("Turn patch 3")) &&
         ok;
    ok = arena->addPatch(polygon({{0.55, -0.1}, {0.85, 0.05}, {0.6, 0.25}}), Kind::Polygon) && ok;
    ok = arena->renamePatch(3, QStringLiteral("black triangle")) && ok;
    // The walls: the cue dragged from 60 s to 40 s, then every block but those of the two left walls (9 to
    // 16) and the green corner kept red at the cue; the corner green from 0 s to the end.
    ok = arena->moveWallChange(60.0, 40.0, 1) && ok;
    std::set<int> red, green = {0, 1, 22, 23};
    for (int b = 0; b < 24; ++b) {
        if ((b < 8 || b > 15) && !green.count(b)) {
            red.insert(b);
        }
    }
    editor->scene()->selectBlocks(red);
    ok = arena->paintBlocks(editor->scene()->selectedBlocks(), 40.0, sim::Colour::Red) && ok;
    editor->scene()->selectBlocks(green);
    ok = arena->paintBlocks(editor->scene()->selectedBlocks(), 0.0, sim::Colour::Green) && ok;
    // The start: a disc drawn in the lower-left corner.
    ok = arena->setStartRegion(sim::FloorPatch::disc({}, {-0.3, -0.55}, 0.25, sim::FloorPatch::kWhite)) && ok;
    // The sub-missions.
    ok = arena->setSubMission(0, QStringLiteral("W"), QStringLiteral("aggregate on the small white disc"),
                              40.0) &&
         ok;
    ok = arena->setSubMission(1, QStringLiteral("G"), QStringLiteral("aggregate on the dark grey patch"),
                              120.0) &&
         ok;
    // The demonstrations, in the demonstrations' mode: scattered on each sub-mission's patch.
    editor->setArenaMode(false);
    editor->setRandomSeed(2026);
    demonstrate(editor, 0, disc({-0.45, 0.1}, 0.27));
    demonstrate(editor, 1, polygon({{0.02, -0.63}, {0.53, -0.63}, {0.53, -0.29}, {0.02, -0.29}}));
    if (!ok || refused || doc->demonstrationCount(0) != 5 || doc->demonstrationCount(1) != 5) {
        std::fprintf(stderr, "dtf-make-example-mission: an edit was refused\n");
        return 1;
    }
    if (!window.saveAs(QString::fromLocal8Bit(argv[1]))) {
        return 1;
    }
    std::printf("wrote %s: %d undo steps\n", argv[1], doc->undoStack()->count());
    return 0;
}
