// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/replay/ReplayRobotItem.h"

#include "sim/robot/Epuck.h"
#include "ui/ColourPalette.h"

#include <QPainter>

#include <cmath>

namespace dtf::ui {

namespace {
constexpr double kRadius = 1000.0 * sim::epuck::kBodyRadius;
}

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

QRectF ReplayRobotItem::boundingRect() const {
    const double r = kRadius + 10.0;
    return {-r, -r, 2 * r, 2 * r};
}

void ReplayRobotItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setPen(QPen(led_ == sim::Colour::Off ? QColor(70, 70, 70) : ColourPalette::led(led_), 9.0));
    painter->setBrush(QColor(214, 232, 200));
    painter->drawEllipse(QPointF(0, 0), kRadius, kRadius);
    painter->setPen(QPen(QColor(20, 20, 20), 5.0, Qt::SolidLine, Qt::RoundCap));
    painter->drawLine(QPointF(kRadius * 0.35, 0), QPointF(kRadius * 0.95, 0)); // heading (local +x)
    // Number and state, upright whatever the heading.
    painter->rotate(-rotation());
    QFont font;
    font.setPixelSize(24);
    font.setBold(true);
    painter->setFont(font);
    painter->setPen(QColor(15, 15, 15));
    painter->drawText(QRectF(-kRadius, -kRadius, 2 * kRadius, 2 * kRadius), Qt::AlignCenter,
                      QStringLiteral("%1\ns%2").arg(index_ + 1).arg(state_));
}

} // namespace dtf::ui
