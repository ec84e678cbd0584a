// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/experiment/ResultsTable.h"
#include "ui/plots/Figure.h"

namespace dtf::ui {

/// Fig. 4 of the paper: the learned weights w1 and w2 over the 80 labelled features of one mission, a row per
/// method and sub-mission (the mean over the designs of the weights of each design's kept controller,
/// DesignRecord::keptWeights). Diverging colours, symmetric about zero: blue asks to minimise a feature
/// (keep away), orange to maximise it (come near), white is indifferent.
class WeightHeatMap : public Figure {
    Q_OBJECT
public:
    /// `featureLabels`: the 80 names (core::FeatureMap::labels of the mission's floor).
    WeightHeatMap(const core::ResultsTable& results, const std::string& mission,
                  const std::vector<std::string>& featureLabels, QWidget* parent = nullptr);
    QString csv() const override;
    /// The rows drawn, bottom to top: label and weights.
    const std::vector<std::pair<QString, std::vector<double>>>& rows() const { return rows_; }
    QCPColorMap* map() const { return map_; }

private:
    std::vector<std::pair<QString, std::vector<double>>> rows_;
    std::vector<std::string> labels_;
    QCPColorMap* map_ = nullptr;
    QString mission_;
};

} // namespace dtf::ui
