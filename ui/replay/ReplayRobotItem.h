// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Colour.h"

#include <QGraphicsItem>

namespace dtf::ui {

/// One e-puck of a replay, to scale: its body, a tick for its heading, a ring in its LED colour, and its
/// number with the index of its current PFSM state.
class ReplayRobotItem : public QGraphicsItem {
public:
    explicit ReplayRobotItem(int index);
    void setFrame(double headingRadians, sim::Colour led, int state);

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    int index_;
    sim::Colour led_ = sim::Colour::Off;
    int state_ = 0;
};

} // namespace dtf::ui
