// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/Colour.h"

#include <QColor>

namespace dtf::ui {

/// How the program draws the simulator's colours: LED and wall-block colours exactly as the simulator
/// defines them, floor grey levels as greys, and an "off" LED as a dark grey so it stays visible.
class ColourPalette {
public:
    static QColor led(sim::Colour c);
    /// A floor grey level in [0, 1] (0 black, 0.5 gray, 1 white).
    static QColor floor(double grey);
};

} // namespace dtf::ui
