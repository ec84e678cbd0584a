// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/experiment/ResultsTable.h"
#include "ui/plots/Figure.h"

namespace dtf::ui {

/// The paper's scatter plots: each design of one mission as a point (d1, d2), its fresh-seed distance to
/// the demonstrations of each sub-mission, a colour and marker per method. Near the origin is good at both;
/// near one axis, good at one sub-mission only.
class DistanceScatter : public Figure {
    Q_OBJECT
public:
    DistanceScatter(const core::ResultsTable& results, const std::string& mission, QWidget* parent = nullptr);
    QString csv() const override;

private:
    QString csv_;
};

} // namespace dtf::ui
