// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QSlider>

namespace dtf::ui {

/// A horizontal slider along a replay's time line on which a click on the groove jumps to that time (and
/// a drag goes on from there), where a plain QSlider pages towards it.
class TimelineSlider : public QSlider {
    Q_OBJECT
public:
    explicit TimelineSlider(QWidget* parent = nullptr);
};

} // namespace dtf::ui
