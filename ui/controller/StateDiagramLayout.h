// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/StateName.h"
#include "sim/control/StateMachine.h"

#include <QFont>
#include <QPainterPath>
#include <QRectF>
#include <QString>

#include <vector>

namespace dtf::ui {

/// Where a PFSM's state diagram puts things, as Graphviz's `dot` lays it out (hierarchical, left to right
/// from state 0): a box per state sized to its text, and per transition a spline and a place for its label,
/// which dot keeps clear of the boxes and of the other labels. StateDiagram draws it; tests check the
/// geometry. Scene units (points), origin at the top left, y down.
struct StateDiagramLayout {
    struct State {
        QRectF box;
        QString text; ///< "s0\nexploration\nτ = 50" (the state's name is core::stateName's)
    };
    struct Transition {
        int from = 0, to = 0;
        QPainterPath path; ///< the spline, from the source box to the base of the arrow head
        QPointF tip;       ///< where the arrow head ends, on the destination box
        QPointF tipBase;   ///< where it begins (the direction of the head)
        QRectF label;      ///< the room dot kept for the label, centred on it
        QString text;      ///< "black-floor β=0.55"
    };
    std::vector<State> states;
    std::vector<Transition> transitions;
    QRectF bounds;

    /// The fonts the diagram is drawn with, and so measured with.
    static QFont stateFont();
    static QFont labelFont();
    /// Lays the machine out, its states named as `role`'s (s0, or A:s0 / B:s0 in a switched controller).
    /// Throws std::runtime_error when Graphviz cannot (its dot plug-in missing).
    static StateDiagramLayout of(const sim::StateMachine& machine,
                                 core::MachineRole role = core::MachineRole::Only);
};

} // namespace dtf::ui
