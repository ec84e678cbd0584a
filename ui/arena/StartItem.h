// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/StartDistribution.h"

#include <QGraphicsItem>

namespace dtf::ui {

/// Where a mission's robots start, drawn faintly over the floor: a start region as a dashed outline with a
/// light hatch, fixed poses as dashed e-pucks with their heading, nothing for a uniform start. Inert (the
/// editor's scene handles the mouse); shared by the editor and the replay (at 0 s).
class StartItem : public QGraphicsItem {
public:
    explicit StartItem(sim::StartDistribution start = {});
    void setStart(sim::StartDistribution start);
    const sim::StartDistribution& start() const { return start_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    sim::StartDistribution start_;
    QRectF bounds_;
};

} // namespace dtf::ui
