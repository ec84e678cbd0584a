// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/StateName.h"
#include "sim/control/StateMachine.h"

#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QString>

namespace dtf::ui {

/// Short labels as the diagram shows them: "attraction\nα = 4.56\nLEDs cyan", "black-floor\nβ = 0.55".
QString behaviourLabel(const sim::Behaviour& b);
QString conditionLabel(const sim::Condition& c);

/// A PFSM drawn as a state diagram, as StateDiagramLayout (Graphviz's dot) lays it out: state 0, the
/// initial one, on the left with an entry arrow, each state a box with its name (core::stateName) and its
/// behaviour and parameters, each transition a spline labelled with its condition.
class StateDiagram {
public:
    /// The drawing as one item holding all of it (its children), its title's top left at (0, 0); the
    /// item's rectangle is the drawing's bounds and paints nothing. Moving the item moves the drawing, so a
    /// view rearranges diagrams without laying them out again.
    static QGraphicsRectItem* item(const sim::StateMachine& machine, const QString& title,
                                   core::MachineRole role = core::MachineRole::Only);
    /// Adds the drawing to scene with its title's top left at origin; returns its bounding rectangle.
    static QRectF draw(QGraphicsScene& scene, const sim::StateMachine& machine, QPointF origin,
                       const QString& title, core::MachineRole role = core::MachineRole::Only);
    /// The number of state boxes and transition arrows drawn by the last call (for tests).
    static int lastStates();
    static int lastArrows();
};

} // namespace dtf::ui
