// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/arena/EpuckPainter.h"

#include "sim/robot/Epuck.h"

#include <QFont>
#include <QPainter>

namespace dtf::ui {

double epuckRadius() {
    return 1000.0 * sim::epuck::kBodyRadius;
}

void paintEpuck(QPainter& painter, const EpuckLook& look, double upright) {
    const double r = epuckRadius();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(look.rim, look.rimWidth, look.dashed ? Qt::DashLine : Qt::SolidLine));
    painter.setBrush(look.shell);
    painter.drawEllipse(QPointF(0, 0), r, r);
    if (look.headingTick) {
        painter.setPen(QPen(QColor(20, 20, 20), 5.0, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(QPointF(r * 0.35, 0), QPointF(r * 0.95, 0)); // the robot's front (local +x)
    }
    if (look.label.isEmpty()) {
        return;
    }
    painter.save();
    painter.rotate(-upright);
    QFont font;
    font.setPixelSize(look.labelPixels);
    font.setBold(true);
    painter.setFont(font);
    painter.setPen(QColor(15, 15, 15));
    painter.drawText(QRectF(-r, -r, 2 * r, 2 * r), Qt::AlignCenter, look.label);
    painter.restore();
}

} // namespace dtf::ui
