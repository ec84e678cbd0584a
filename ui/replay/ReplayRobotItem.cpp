// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/replay/ReplayRobotItem.h"

#include "core/control/StateName.h"
#include "ui/ColourPalette.h"
#include "ui/arena/EpuckPainter.h"

#include <QPainter>

#include <cmath>

namespace dtf::ui {

ReplayRobotItem::ReplayRobotItem(int index) : index_(index) {
    setZValue(10.0);
}

void ReplayRobotItem::setFrame(double headingRadians, sim::Colour led, int state) {
    // Scene y points down: a heading of theta counter-clockwise is -theta on screen.
    setRotation(-headingRadians * 180.0 / M_PI);
    if (led != led_ || state != state_) {
        led_ = led;
        state_ = state;
        update();
    }
}

void ReplayRobotItem::setSwitched(bool switched) {
    if (switched != switched_) {
        switched_ = switched;
        update();
    }
}

QString ReplayRobotItem::stateName() const {
    return QString::fromStdString(core::recordedStateName(state_, switched_));
}

QRectF ReplayRobotItem::boundingRect() const {
    const double r = epuckRadius() + 10.0;
    return {-r, -r, 2 * r, 2 * r};
}

void ReplayRobotItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    // The rim shows the LED colour; number and state upright whatever the heading.
    EpuckLook look;
    look.rim = led_ == sim::Colour::Off ? QColor(70, 70, 70) : ColourPalette::led(led_);
    look.rimWidth = 9.0;
    look.headingTick = true;
    look.label = QStringLiteral("%1\n%2").arg(index_ + 1).arg(stateName());
    look.labelPixels = 24;
    paintEpuck(*painter, look, rotation());
}

} // namespace dtf::ui
