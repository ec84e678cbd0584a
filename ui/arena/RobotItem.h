// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QGraphicsItem>

namespace dtf::ui {

/// One e-puck of a demonstration, to scale (7 cm across), with its number (1-based). Selectable, but it
/// never moves itself: ArenaScene turns drags into undo commands, and the item follows the document.
/// A ghost is a faint, inert marker of another sub-mission's demonstration.
class RobotItem : public QGraphicsItem {
public:
    RobotItem(int index, bool ghost);

    int index() const { return index_; }
    bool isGhost() const { return ghost_; }

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    enum { Type = UserType + 1 };
    int type() const override { return Type; }

private:
    int index_;
    bool ghost_;
};

} // namespace dtf::ui
