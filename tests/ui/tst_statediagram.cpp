// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
// The state diagram's layout: Graphviz's dot places the transition labels, and no two
// labels, and no label and state box, overlap, for the machines real designs raced (the design workload's
// 276 controllers) and 100 random 4-state TuttiFrutti machines.
#include "base/JsonFile.h"
#include "base/RandomGenerator.h"
#include "core/control/FsmString.h"
#include "core/control/ParameterSpace.h"
#include "core/tuning/SamplingModel.h"
#include "ui/controller/StateDiagram.h"
#include "ui/controller/StateDiagramLayout.h"

#include <QApplication>
#include <QGraphicsScene>
#include <QTest>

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
};

QTEST_MAIN(TestStateDiagram)
#include "tst_statediagram.moc"
