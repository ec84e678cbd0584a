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

/// A PFSM drawn as a state diagram in a scene: the states on a circle (state 0, the initial one, marked by an
/// entry arrow), each a box with its behaviour and parameters, and each transition an arrow labelled with
/// its condition; the two directions between a pair of states curve apart. `origin` places the drawing.
class StateDiagram {
public:
    /// Adds the machine's items to scene at origin; returns their bounding rectangle.
    static QRectF draw(QGraphicsScene& scene, const sim::StateMachine& machine, QPointF origin,
                       const QString& title);
    /// How far the drawing reaches left of its origin (the circle's radius and half a box).
    static double extent(const sim::StateMachine& machine);
    /// The number of state boxes and transition arrows drawn by the last call (for tests).
    static int lastStates();
    static int lastArrows();
};

} // namespace dtf::ui
