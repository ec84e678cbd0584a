// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>
#include <QString>

class QPainter;

namespace dtf::ui {

/// How one e-puck is drawn: its shell, the rim around it (in the LED colour, or the selection's), an
/// optional tick for its heading and a label. Scene units are millimetres, the robot at the origin facing
/// +x (the item's rotation turns it).
struct EpuckLook {
    QColor shell{214, 232, 200}; ///< the e-puck's pale green
    QColor rim{30, 30, 30};
    double rimWidth = 3.0;
    bool dashed = false;
    bool headingTick = false;
    QString label;
    int labelPixels = 34;
};

/// Draws the e-puck of `look` to scale (7 cm across); `upright` is the item's rotation in degrees, undone
/// for the label so that it reads the right way up whatever the heading.
void paintEpuck(QPainter& painter, const EpuckLook& look, double upright = 0.0);

/// The body's radius in scene units (mm).
double epuckRadius();

} // namespace dtf::ui
