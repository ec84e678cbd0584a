// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
//
// dtf_bench_editor: how smooth the demonstration editor is. The real window (offscreen, or on the display
// given by QT_QPA_PLATFORM) opens mission CD; a 20-robot selection and then one robot are dragged around
// the arena by synthetic mouse moves, part of the way against the walls (where a group drag searches for how
// far it may go). Each mouse-move event is timed from its dispatch through the undo command, the document,
// the scene, the feature chart and a synchronous repaint of the arena view, in wall and thread CPU time.
// Then, in the arena mode, a vertex of a pentagon added to the floor is dragged the same way (each move a new
// floor: the rules checked, the arena and every feature recomputed), and its median is set against the
// single robot's of the same run. Targets: under 8 ms per mouse-move event; a vertex no slower than a robot
// in the same run, and no slower than a robot was before the arena editor (kRobotBefore, the committed
// result of 2026-12-17; the distance line's relayout, throttled since, was most of that).
#include "bench/ThreadCpuTime.h"
#include "ui/MainWindow.h"
#include "ui/arena/ArenaItem.h"
#include "ui/document/MissionDocument.h"
#include "ui/editor/ArenaPanel.h"
#include "ui/editor/ArenaScene.h"
#include "ui/editor/ArenaView.h"
#include "ui/editor/DemonstrationEditor.h"

#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QStandardPaths>
#include <QTest>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

/// One robot's median per mouse move before the arena editor, ms (bench/results/editor.txt of 2026-12-17,
/// offscreen and xcb).
constexpr double kRobotBeforeOffscreen = 4.86, kRobotBeforeXcb = 4.70;

double threadCpuMs() {
    return 1e3 * dtf::bench::threadCpuSeconds();
}

void send(dtf::ui::ArenaView* view, QEvent::Type type, dtf::sim::Vec2 at, Qt::MouseButtons held) {
    const QPointF local = view->mapFromScene(dtf::ui::toScene(at));
    QMouseEvent e(type, local, view->viewport()->mapToGlobal(local),
                  type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, held, {});
    QApplication::sendEvent(view->viewport(), &e);
}

struct Timing {
    std::vector<double> wall, cpu;
};

/// Drags from `from` along a circle of `radius` around it, `moves` mouse moves, repainting after each.
Timing dragAround(dtf::ui::ArenaView* view, dtf::sim::Vec2 from, double radius, int moves) {
    Timing t;
    send(view, QEvent::MouseButtonPress, from, Qt::LeftButton);
    for (int i = 1; i <= moves; ++i) {
        const double a = 2.0 * M_PI * 3.0 * i / moves; // three turns
        const double r = radius * std::min(1.0, 4.0 * i / moves);
        const dtf::sim::Vec2 at = from + dtf::sim::Vec2{r * std::cos(a), r * std::sin(a)};
        const auto w0 = std::chrono::steady_clock::now();
        const double c0 = threadCpuMs();
        send(view, QEvent::MouseMove, at, Qt::LeftButton);
        QApplication::processEvents(); // queued work: the chart's replot
        view->viewport()->repaint();   // the frame the user sees, drawn now rather than when the loop idles
        t.cpu.push_back(threadCpuMs() - c0);
        t.wall.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
    }
    send(view, QEvent::MouseButtonRelease, from, Qt::NoButton);
    return t;
}

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void report(const char* what, const Timing& t) {
    std::printf(
        "%-34s: median %6.2f ms wall (%6.2f cpu)   95%% %6.2f ms wall (%6.2f cpu)   max %6.2f ms wall   "
        "(%zu moves)\n",
        what, quantile(t.wall, 0.5), quantile(t.cpu, 0.5), quantile(t.wall, 0.95), quantile(t.cpu, 0.95),
        quantile(t.wall, 1.0), t.wall.size());
}

} // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("dtf-studio"));
    QApplication::setApplicationName(QStringLiteral("DTF Studio benchmark"));
    QStandardPaths::setTestModeEnabled(true);
    int moves = 600;
    for (int i = 1; i + 1 < argc; ++i) {
        if (QByteArray(argv[i]) == "--moves") {
            moves = std::max(20, std::atoi(argv[i + 1]));
        }
    }

    dtf::ui::MainWindow window(QStringLiteral(DTF_MISSIONS_DIR));
    window.setPrompts(
        [](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Discard; },
        [](const QString&, const QString&) {});
    window.resize(1280, 820);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window) ||
        !window.openFile(QStringLiteral(DTF_MISSIONS_DIR "/CD.json"))) {
        std::fprintf(stderr, "dtf_bench_editor: cannot show the window on CD.json\n");
        return 1;
    }
    QApplication::processEvents();
    dtf::ui::DemonstrationEditor* editor = window.editor();
    editor->view()->fitToWindow();
    editor->actions().showGhosts->setChecked(true);
    editor->scene()->setGhostsVisible(true); // the heaviest view: 100 faint robots of sub-mission D as well
    std::printf("# DTF Studio editor benchmark: mouse-move events of a drag in the real window (%s platform, "
                "%dx%d, arena at %.0f px/m), each from dispatch to a repainted view\n",
                qPrintable(QGuiApplication::platformName()), window.width(), window.height(),
                editor->view()->pixelsPerMetre());

    // 20 robots: the grid of a new demonstration, all selected, dragged around and against the walls.
    editor->addEmptyDemonstration();
    editor->actions().selectAll->trigger();
    const int stepsBefore = window.document()->undoStack()->count();
    const auto& robots =
        window.document()->robots(editor->currentSubMission(), editor->currentDemonstration());
    const Timing group = dragAround(editor->view(), robots[7], 0.7, moves);
    report("drag of a 20-robot selection", group);
    // One robot through the others of a demonstration (placed at the nearest free place each move).
    editor->setCurrent(0, 0);
    editor->scene()->selectRobots({});
    const auto& one = window.document()->robots(0, 0);
    const Timing single = dragAround(editor->view(), one[0], 0.6, moves);
    report("drag of one robot", single);
    // A vertex of a pentagon on the floor, in the arena mode, around a circle that runs into the walls and
    // across the pentagon's own edges.
    editor->setArenaMode(true);
    dtf::core::Region pentagon;
    for (int k = 0; k < 5; ++k) {
        const double a = 2.0 * M_PI * k / 5.0;
        pentagon.polygon.push_back({-0.3 + 0.25 * std::cos(a), 0.2 + 0.25 * std::sin(a)});
    }
    if (!editor->arenaPanel()->addPatch(pentagon, dtf::ui::ArenaPanel::PatchKind::Polygon)) {
        std::fprintf(stderr, "dtf_bench_editor: the pentagon was refused\n");
        return 1;
    }
    const int patch = static_cast<int>(window.document()->mission().floor.size()) - 1;
    editor->scene()->selectPatch(patch);
    const dtf::sim::Vec2 vertex =
        window.document()->mission().floor[static_cast<std::size_t>(patch)].vertices()[0];
    const Timing reshape = dragAround(editor->view(), vertex, 0.7, moves);
    report("drag of a patch vertex", reshape);
    std::printf("undo steps added: %d (one per drag, and one for the pentagon)\n",
                window.document()->undoStack()->count() - stepsBefore);
    const double worst =
        std::max({quantile(group.wall, 0.5), quantile(single.wall, 0.5), quantile(reshape.wall, 0.5)});
    std::printf("target: median under 8 ms per mouse-move event: %s (%.2f ms)\n",
                worst < 8.0 ? "met" : "NOT met", worst);
    const double vertexMedian = quantile(reshape.wall, 0.5), robotMedian = quantile(single.wall, 0.5);
    std::printf("patch vertex / robot, median wall time per mouse move: %.2f\n", vertexMedian / robotMedian);
    std::printf(
        "target: a patch vertex's median no slower than one robot's: %s (%.2f ms against %.2f ms, ratio "
        "%.2f)\n",
        vertexMedian <= robotMedian ? "met" : "NOT met", vertexMedian, robotMedian,
        vertexMedian / robotMedian);
    const bool xcb = QGuiApplication::platformName() == QLatin1String("xcb");
    const double before = xcb ? kRobotBeforeXcb : kRobotBeforeOffscreen;
    std::printf(
        "target: a patch vertex's median no slower than one robot's before the arena editor: %s (%.2f ms "
        "against %.2f ms)\n",
        vertexMedian <= before ? "met" : "NOT met", vertexMedian, before);
    return 0;
}
