// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/arena/RobotItem.h"

#include "ui/arena/EpuckPainter.h"

#include <QPainter>

namespace dtf::ui {

RobotItem::RobotItem(int index, bool ghost) : index_(index), ghost_(ghost) {
    setFlag(ItemIsSelectable, !ghost);
    setZValue(ghost ? 1.0 : 10.0);
    setAcceptedMouseButtons(ghost ? Qt::NoButton : Qt::AllButtons);
    // Drawn once per zoom level and selection state, then moved as a pixmap: a drag only moves items.
    setCacheMode(DeviceCoordinateCache);
}

QRectF RobotItem::boundingRect() const {
    const double r = epuckRadius() + 4.0;
    return {-r, -r, 2 * r, 2 * r};
}

QPainterPath RobotItem::shape() const {
    QPainterPath p;
    p.addEllipse(QPointF(0, 0), epuckRadius(), epuckRadius());
    return p;
}

void RobotItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    EpuckLook look;
    if (ghost_) { // faint and dashed, no number
        look.shell = QColor(120, 150, 230, 50);
        look.rim = QColor(30, 60, 160, 110);
        look.rimWidth = 2.0;
        look.dashed = true;
    } else if (isSelected()) {
        look.shell = QColor(190, 220, 255);
        look.rim = QColor(0, 110, 230);
        look.rimWidth = 6.0;
    }
    if (!ghost_) {
        look.label = QString::number(index_ + 1);
    }
    paintEpuck(*painter, look);
}

} // namespace dtf::ui
