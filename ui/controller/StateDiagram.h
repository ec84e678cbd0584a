// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/control/StateMachine.h"

#include <QGraphicsScene>
#include <QString>

namespace dtf::ui {

/// Short labels as the diagram shows them: "attraction\nα = 4.56\nLEDs cyan", "black-floor\nβ = 0.55".
QString behaviourLabel(const sim::Behaviour& b);
QString conditionLabel(const sim::Condition& c);

/// A PFSM drawn as a state diagram in a scene, as StateDiagramLayout (Graphviz's dot) lays it out: state 0,
/// the initial one, on the left with an entry arrow, each state a box with its behaviour and parameters,
/// each transition a spline labelled with its condition. `origin` is the top left of the drawing (its title).
class StateDiagram {
public:
    /// Adds the machine's items to scene at origin; returns their bounding rectangle.
    static QRectF draw(QGraphicsScene& scene, const sim::StateMachine& machine, QPointF origin,
                       const QString& title);
    /// The number of state boxes and transition arrows drawn by the last call (for tests).
    static int lastStates();
    static int lastArrows();
};

} // namespace dtf::ui
