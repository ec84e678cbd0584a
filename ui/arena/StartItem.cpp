// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/arena/StartItem.h"

#include "ui/arena/ArenaItem.h"
#include "ui/arena/EpuckPainter.h"
#include "ui/arena/PatchPath.h"

#include <QPainter>

#include <cmath>

namespace dtf::ui {

namespace {
const QColor kStartColour(150, 40, 170); // apart from the floor's greys, the LEDs and the selection's blue
}

StartItem::StartItem(sim::StartDistribution start) {
    setZValue(2.0); // over the floor, under the demonstrations' robots
    setAcceptedMouseButtons(Qt::NoButton);
    setStart(std::move(start));
}

void StartItem::setStart(sim::StartDistribution start) {
    prepareGeometryChange();
    start_ = std::move(start);
    bounds_ = {};
    if (start_.isFixed()) {
        const double r = epuckRadius() + 6.0;
        for (const sim::Pose& p : start_.poses()) {
            bounds_ |= QRectF(toScene(p.position) - QPointF(r, r), QSizeF(2 * r, 2 * r));
        }
    } else if (start_.region()) {
        bounds_ = patchPath(*start_.region()).boundingRect().adjusted(-6, -6, 6, 6);
    }
    update();
}

QRectF StartItem::boundingRect() const {
    return bounds_;
}

void StartItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing);
    if (start_.isFixed()) {
        for (const sim::Pose& p : start_.poses()) {
            painter->save();
            painter->translate(toScene(p.position));
            const double degrees = -p.heading * 180.0 / M_PI; // y points down on screen
            painter->rotate(degrees);
            EpuckLook look;
            look.shell = QColor(kStartColour.red(), kStartColour.green(), kStartColour.blue(), 40);
            look.rim = QColor(kStartColour.red(), kStartColour.green(), kStartColour.blue(), 170);
            look.rimWidth = 3.0;
            look.dashed = true;
            look.headingTick = true;
            paintEpuck(*painter, look, degrees);
            painter->restore();
        }
    } else if (start_.region()) {
        const QPainterPath path = patchPath(*start_.region());
        QColor fill = kStartColour;
        fill.setAlpha(45);
        painter->setBrush(QBrush(fill, Qt::BDiagPattern));
        painter->setPen(Qt::NoPen);
        painter->drawPath(path);
        painter->setPen(QPen(kStartColour, 5.0, Qt::DashLine));
        painter->setBrush(Qt::NoBrush);
        painter->drawPath(path);
    }
    painter->restore();
}

} // namespace dtf::ui
