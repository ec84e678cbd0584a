// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/ColourPalette.h"

#include <algorithm>

namespace dtf::ui {

QColor ColourPalette::led(sim::Colour c) {
    if (c == sim::Colour::Off) {
        return QColor(60, 60, 60);
    }
    const sim::Rgb v = sim::rgb(c);
    return QColor(v.r, v.g, v.b);
}

QColor ColourPalette::floor(double grey) {
    const int level = static_cast<int>(std::clamp(grey, 0.0, 1.0) * 255.0 + 0.5);
    return QColor(level, level, level);
}

} // namespace dtf::ui
