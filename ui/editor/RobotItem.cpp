// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/RobotItem.h"

#include "sim/robot/Epuck.h"

#include <QFont>
#include <QPainter>

namespace dtf::ui {

namespace {
constexpr double kRadius = 1000.0 * sim::epuck::kBodyRadius; // mm
}

RobotItem::RobotItem(int index, bool ghost) : index_(index), ghost_(ghost) {
    setFlag(ItemIsSelectable, !ghost);
    setZValue(ghost ? 1.0 : 10.0);
    setAcceptedMouseButtons(ghost ? Qt::NoButton : Qt::AllButtons);
    // Drawn once per zoom level and selection state, then moved as a pixmap: a drag only moves items.
    setCacheMode(DeviceCoordinateCache);
}

QRectF RobotItem::boundingRect() const {
    const double r = kRadius + 4.0;
    return {-r, -r, 2 * r, 2 * r};
}

QPainterPath RobotItem::shape() const {
    QPainterPath p;
    p.addEllipse(QPointF(0, 0), kRadius, kRadius);
    return p;
}

void RobotItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing);
    if (ghost_) {
        painter->setPen(QPen(QColor(30, 60, 160, 110), 2.0, Qt::DashLine));
        painter->setBrush(QColor(120, 150, 230, 50));
        painter->drawEllipse(QPointF(0, 0), kRadius, kRadius);
        return;
    }
    // Body: the e-puck's pale green shell with a dark rim; selected ones in the highlight colour.
    const bool selected = isSelected();
    painter->setPen(QPen(selected ? QColor(0, 110, 230) : QColor(30, 30, 30), selected ? 6.0 : 3.0));
    painter->setBrush(selected ? QColor(190, 220, 255) : QColor(214, 232, 200));
    painter->drawEllipse(QPointF(0, 0), kRadius, kRadius);
    QFont font;
    font.setPixelSize(34);
    font.setBold(true);
    painter->setFont(font);
    painter->setPen(QColor(20, 20, 20));
    painter->drawText(QRectF(-kRadius, -kRadius, 2 * kRadius, 2 * kRadius), Qt::AlignCenter,
                      QString::number(index_ + 1));
}

} // namespace dtf::ui
