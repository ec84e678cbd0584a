// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The state diagram's layout: Graphviz's dot places the transition labels, and no two
// labels, and no label and state box, overlap, for the machines real designs raced (the design workload's
// 276 controllers) and 100 random 4-state TuttiFrutti machines. The Controller tab's view: the diagram
// fitted on open, readable at 1280x800, zoomed by the wheel and the keys, panned by a drag; a switched
// controller's machines stacked in a tall view and side by side in a wide one; states named as
// core::stateName names them.
#include "base/JsonFile.h"
#include "base/RandomGenerator.h"
#include "core/control/FsmString.h"
#include "core/control/ParameterSpace.h"
#include "core/control/StateName.h"
#include "core/design/RunFolder.h"
#include "core/tuning/SamplingModel.h"
#include "ui/controller/ControllerView.h"
#include "ui/controller/StateDiagram.h"
#include "ui/controller/StateDiagramLayout.h"

#include <QApplication>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsView>
#include <QTest>
#include <QWheelEvent>

#include <set>

using namespace dtf;

namespace {
/// What overlaps in a layout, in words; empty when nothing does. Rectangles touching along an edge (or
/// by less than half a point, dot's rounding) do not count.
QString overlaps(const ui::StateDiagramLayout& l) {
    const auto meet = [](QRectF a, QRectF b) {
        return a.adjusted(0.5, 0.5, -0.5, -0.5).intersects(b.adjusted(0.5, 0.5, -0.5, -0.5));
    };
    QStringList out;
    for (std::size_t i = 0; i < l.transitions.size(); ++i) {
        for (std::size_t j = i + 1; j < l.transitions.size(); ++j) {
            if (meet(l.transitions[i].label, l.transitions[j].label)) {
                out << QStringLiteral("labels %1 and %2").arg(i).arg(j);
            }
        }
        for (std::size_t s = 0; s < l.states.size(); ++s) {
            if (meet(l.transitions[i].label, l.states[s].box)) {
                out << QStringLiteral("label %1 and state %2").arg(i).arg(s);
            }
        }
    }
    for (std::size_t a = 0; a < l.states.size(); ++a) {
        for (std::size_t b = a + 1; b < l.states.size(); ++b) {
            if (meet(l.states[a].box, l.states[b].box)) {
                out << QStringLiteral("states %1 and %2").arg(a).arg(b);
            }
        }
    }
    return out.join(QStringLiteral(", "));
}

void check(const std::string& fsm) {
    const sim::StateMachine m = core::parseFsmString(fsm);
    const ui::StateDiagramLayout l = ui::StateDiagramLayout::of(m);
    QCOMPARE(l.states.size(), m.states.size());
    std::size_t transitions = 0;
    for (const auto& s : m.states) {
        transitions += s.transitions.size();
    }
    QCOMPARE(l.transitions.size(), transitions);
    for (const auto& t : l.transitions) {
        // Each label's room holds its text, and each arrow ends on its destination's box.
        QVERIFY(!t.label.isEmpty() && !t.text.isEmpty());
        const QRectF to = l.states[static_cast<std::size_t>(t.to)].box.adjusted(-2, -2, 2, 2);
        QVERIFY2(to.contains(t.tip), fsm.c_str());
        QVERIFY(!t.path.isEmpty());
    }
    const QString problem = overlaps(l);
    QVERIFY2(problem.isEmpty(), qPrintable(QString::fromStdString(fsm) + QStringLiteral(": ") + problem));
}

/// The controller of a committed design (bench/results/twelve-missions/runs/<mission>/<method>/design-<n>).
core::ControllerDescription designed(const char* run) {
    return core::RunFolder(std::string(DTF_RUNS_DIR "/") + run).result().controller;
}
/// A DTF-2SO design: two machines of four states, each state with three or four transitions.
core::ControllerDescription switchedDesign() {
    return designed("EA/2so/design-1");
}

QGraphicsView* diagramOf(const ui::ControllerView& v) {
    return v.findChild<QGraphicsView*>();
}

std::vector<const QGraphicsSimpleTextItem*> texts(const QGraphicsView* view) {
    std::vector<const QGraphicsSimpleTextItem*> out;
    for (const QGraphicsItem* i : view->scene()->items()) {
        if (const auto* t = qgraphicsitem_cast<const QGraphicsSimpleTextItem*>(i)) {
            out.push_back(t);
        }
    }
    return out;
}

/// The height of the em of the smallest text of the diagram, in pixels on the screen.
double smallestTextPixels(const QGraphicsView* view) {
    double smallest = 1e9;
    for (const QGraphicsSimpleTextItem* t : texts(view)) {
        const QFont f = t->font();
        const double em = f.pixelSize() > 0 ? f.pixelSize() : f.pointSizeF() * view->logicalDpiY() / 72.0;
        smallest = std::min(smallest, em * t->sceneTransform().m22() * view->transform().m22());
    }
    return smallest;
}

/// The drawing in viewport pixels.
QRect drawnRect(const QGraphicsView* view) {
    return view->mapFromScene(view->scene()->itemsBoundingRect()).boundingRect();
}

/// The scene point under the middle of the view.
QPointF centre(const QGraphicsView* view) {
    return view->mapToScene(view->viewport()->rect().center());
}

void wheel(QGraphicsView* view, int notches, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    const QPointF at = view->viewport()->rect().center();
    QWheelEvent e(at, view->viewport()->mapToGlobal(at), QPoint(), QPoint(0, 120 * notches), Qt::NoButton,
                  modifiers, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view->viewport(), &e);
}

/// The top left corner of the title of a switched controller's machine for sub-mission 1 or 2.
QRectF machineTitle(const QGraphicsView* view, int subMission) {
    for (const QGraphicsSimpleTextItem* t : texts(view)) {
        if (t->text().contains(QStringLiteral("sub-mission %1").arg(subMission), Qt::CaseInsensitive)) {
            return t->sceneBoundingRect();
        }
    }
    return {};
}
} // namespace

class TestStateDiagram : public QObject {
    Q_OBJECT

private slots:
    void machinesOfRealDesigns() {
        const nlohmann::json w = base::loadJson(DTF_WORKLOAD_FILE);
        std::set<std::string> fsms;
        for (const nlohmann::json& e : w["experiments"]) {
            fsms.insert(e["fsm"].get<std::string>());
        }
        QVERIFY(fsms.size() > 200);
        for (const std::string& f : fsms) {
            check(f);
            if (QTest::currentTestFailed()) {
                return;
            }
        }
    }

    void randomFourStateMachines() {
        const core::ParameterSpace& space = core::ParameterSpace::tuttiFrutti();
        base::RandomGenerator rng(20);
        int drawn = 0;
        while (drawn < 100) {
            const sim::StateMachine m = space.toMachine(core::sampleUniform(space.space(), rng, 2));
            if (m.states.size() != 4) {
                continue;
            }
            ++drawn;
            check(core::formatFsmString(m));
            if (QTest::currentTestFailed()) {
                return;
            }
        }
    }

    void theDrawingIsTheLayout() {
        // The scene shows the laid-out boxes and labels: one box per state, one arrow per transition.
        sim::StateMachine m;
        const nlohmann::json w = base::loadJson(DTF_WORKLOAD_FILE);
        for (const nlohmann::json& e : w["experiments"]) {
            m = core::parseFsmString(e["fsm"].get<std::string>());
            if (m.states.size() == 3) {
                break;
            }
        }
        QCOMPARE(m.states.size(), std::size_t{3});
        int transitions = 0;
        for (const auto& st : m.states) {
            transitions += static_cast<int>(st.transitions.size());
        }
        QGraphicsScene scene;
        const QRectF drawn = ui::StateDiagram::draw(scene, m, QPointF(0, 0), QStringLiteral("test"));
        QCOMPARE(ui::StateDiagram::lastStates(), 3);
        QCOMPARE(ui::StateDiagram::lastArrows(), transitions);
        const ui::StateDiagramLayout l = ui::StateDiagramLayout::of(m);
        QVERIFY(drawn.width() >= l.bounds.width() && drawn.height() >= l.bounds.height());
    }

    void theDiagramIsFittedAndReadable() {
        // The room the Controller tab's view has in a 1280x800 window (menus, tabs, status bar aside).
        ui::ControllerView v;
        v.resize(1280, 720);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        v.setController(switchedDesign(), QStringLiteral("EA, DTF-2SO"));
        QApplication::processEvents();
        QGraphicsView* view = diagramOf(v);
        QVERIFY(view != nullptr);
        const QRect room = view->viewport()->rect();
        // Fitted: all of it in sight, and filling most of the view one way or the other.
        const QRect drawn = drawnRect(view);
        QVERIFY2(room.adjusted(-1, -1, 1, 1).contains(drawn), qPrintable(QStringLiteral("%1,%2 %3x%4")
                                                                             .arg(drawn.x())
                                                                             .arg(drawn.y())
                                                                             .arg(drawn.width())
                                                                             .arg(drawn.height())));
        QVERIFY2(drawn.width() >= 0.9 * room.width() || drawn.height() >= 0.9 * room.height(),
                 qPrintable(QStringLiteral("%1x%2 in %3x%4")
                                .arg(drawn.width())
                                .arg(drawn.height())
                                .arg(room.width())
                                .arg(room.height())));
        // Readable: no text under 10 pixels (a transition label's em).
        QVERIFY2(smallestTextPixels(view) >= 10.0, qPrintable(QString::number(smallestTextPixels(view))));
    }

    void theWheelAndTheKeysZoomAndADragPans() {
        ui::ControllerView v;
        v.resize(1280, 720);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        v.setController(switchedDesign(), QStringLiteral("EA, DTF-2SO"));
        QApplication::processEvents();
        QGraphicsView* view = diagramOf(v);
        QVERIFY(view != nullptr);
        const QRect room = view->viewport()->rect();
        const double fitted = view->transform().m11();
        wheel(view, 2);
        QVERIFY2(view->transform().m11() > fitted * 1.2,
                 qPrintable(QString::number(view->transform().m11())));
        wheel(view, -1, Qt::ControlModifier);
        const double afterWheel = view->transform().m11();
        QVERIFY(afterWheel < fitted * 1.2 && afterWheel > fitted);
        view->setFocus();
        QTest::keyClick(view, Qt::Key_Plus, Qt::ControlModifier);
        QVERIFY(view->transform().m11() > afterWheel * 1.1);
        QTest::keyClick(view, Qt::Key_Minus, Qt::ControlModifier);
        QTest::keyClick(view, Qt::Key_Minus, Qt::ControlModifier);
        QVERIFY(view->transform().m11() < afterWheel);
        QTest::keyClick(view, Qt::Key_Plus, Qt::ControlModifier);
        QTest::keyClick(view, Qt::Key_Plus, Qt::ControlModifier);
        QTest::keyClick(view, Qt::Key_Plus, Qt::ControlModifier);

        // Zoomed in, a drag pans: the point under the middle moves against the drag.
        const QPointF before = centre(view);
        const QPoint from = room.center();
        QTest::mousePress(view->viewport(), Qt::LeftButton, Qt::NoModifier, from);
        for (int k = 1; k <= 10; ++k) {
            QTest::mouseMove(view->viewport(), from + QPoint(10 * k, 6 * k));
        }
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, Qt::NoModifier, from + QPoint(100, 60));
        const QPointF after = centre(view);
        QVERIFY2(after.x() < before.x() - 20 && after.y() < before.y() - 10,
                 qPrintable(QStringLiteral("(%1, %2) -> (%3, %4)")
                                .arg(before.x())
                                .arg(before.y())
                                .arg(after.x())
                                .arg(after.y())));

        // Ctrl+0 fits again.
        QTest::keyClick(view, Qt::Key_0, Qt::ControlModifier);
        QVERIFY2(std::abs(view->transform().m11() - fitted) < 1e-6 * fitted,
                 qPrintable(QString::number(view->transform().m11())));
        QVERIFY(room.adjusted(-1, -1, 1, 1).contains(drawnRect(view)));
    }

    void aSwitchedControllerIsStackedInATallViewAndSideBySideInAWideOne() {
        ui::ControllerView v;
        v.resize(1800, 450);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        v.setController(switchedDesign(), QStringLiteral("EA, DTF-2SO"));
        QApplication::processEvents();
        QGraphicsView* view = diagramOf(v);
        QRectF a = machineTitle(view, 1), b = machineTitle(view, 2);
        QVERIFY(!a.isEmpty() && !b.isEmpty());
        QVERIFY2(b.left() > a.right() && std::abs(b.top() - a.top()) < 1.0, "side by side in a wide view");
        // Made tall, the same view stacks them, and fits them again.
        v.resize(700, 1000);
        QApplication::processEvents();
        a = machineTitle(view, 1);
        b = machineTitle(view, 2);
        QVERIFY2(b.top() > a.bottom() && std::abs(b.left() - a.left()) < 1.0, "stacked in a tall view");
        const QRect drawn = drawnRect(view), room = view->viewport()->rect();
        QVERIFY(room.adjusted(-1, -1, 1, 1).contains(drawn));
        QVERIFY(drawn.width() >= 0.9 * room.width() || drawn.height() >= 0.9 * room.height());
        // And wide again, side by side.
        v.resize(1800, 450);
        QApplication::processEvents();
        a = machineTitle(view, 1);
        b = machineTitle(view, 2);
        QVERIFY(b.left() > a.right());
    }

    void statesAreNamedAsEverywhereElse() {
        // The boxes say s0..s3 in a single machine, A:s0.. and B:s0.. in a switched controller's two:
        // the names the replay gives the robots' states (core::recordedStateName).
        QCOMPARE(QString::fromStdString(core::stateName(core::MachineRole::Only, 1)), QStringLiteral("s1"));
        QCOMPARE(QString::fromStdString(core::stateName(core::MachineRole::Second, 1)),
                 QStringLiteral("B:s1"));
        QCOMPARE(QString::fromStdString(core::recordedStateName(5, true)), QStringLiteral("B:s1"));
        QCOMPARE(QString::fromStdString(core::recordedStateName(5, false)), QStringLiteral("B:s1"));
        QCOMPARE(QString::fromStdString(core::recordedStateName(2, true)), QStringLiteral("A:s2"));
        QCOMPARE(QString::fromStdString(core::recordedStateName(2, false)), QStringLiteral("s2"));
        ui::ControllerView v;
        v.resize(1000, 700);
        const auto firstLines = [&v] {
            QStringList out;
            for (const QGraphicsSimpleTextItem* t : texts(diagramOf(v))) {
                out << t->text().section('\n', 0, 0);
            }
            return out;
        };
        v.setController(designed("AE/mo/design-2"), QStringLiteral("four states"));
        QStringList lines = firstLines();
        for (int k = 0; k < 4; ++k) {
            QVERIFY2(lines.contains(QStringLiteral("s%1").arg(k)), qPrintable(lines.join(' ')));
        }
        v.setController(switchedDesign(), QStringLiteral("switched"));
        lines = firstLines();
        for (int k = 0; k < 4; ++k) {
            for (const char* m : {"A", "B"}) {
                const QString name = QStringLiteral("%1:s%2").arg(QLatin1String(m)).arg(k);
                QVERIFY2(lines.contains(name), qPrintable(name + QStringLiteral(" in ") + lines.join(' ')));
            }
        }
        for (const QString& l : lines) {
            QVERIFY2(!l.startsWith(QStringLiteral("state ")), qPrintable(l));
        }
    }
};

QTEST_MAIN(TestStateDiagram)
#include "tst_statediagram.moc"
