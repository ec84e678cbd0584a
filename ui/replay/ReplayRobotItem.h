// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Colour.h"

#include <QGraphicsItem>

namespace dtf::ui {

/// One e-puck of a replay, to scale: its body, a tick for its heading, a ring in its LED colour, and its
/// number with the name of its current PFSM state (core::recordedStateName: "s1", or "A:s1" / "B:s1" in a
/// switched controller, as the state diagram names it).
class ReplayRobotItem : public QGraphicsItem {
public:
    explicit ReplayRobotItem(int index);
    /// `state` as recorded; `switched` whether the controller is a switched one.
    void setFrame(double headingRadians, sim::Colour led, int state);
    void setSwitched(bool switched);
    /// The state's name as drawn now.
    QString stateName() const;

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    int index_;
    sim::Colour led_ = sim::Colour::Off;
    int state_ = 0;
    bool switched_ = false;
};

} // namespace dtf::ui
