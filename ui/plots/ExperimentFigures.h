// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/experiment/ResultsTable.h"

#include <QSize>
#include <QStringList>

#include <memory>
#include <vector>

namespace dtf::ui {

class Figure;

/// All figures of an experiment, as the paper has them: the L2 box-plots of every mission and method, and per
/// mission the heat-map of the learned weights, the d1-d2 scatter plot and the convergence of each design.
/// The desktop program shows them; `dtf figures` exports them with export() and no display.
class ExperimentFigures {
public:
    struct Item {
        QString name; ///< the file name without extension: "l2-boxplot", "weights-DE", ...
        std::unique_ptr<Figure> figure;
    };
    /// Feature labels come from the mission of each design's run folder (mission.json), or the paper's
    /// floor when that is missing.
    static std::vector<Item> build(const core::ResultsTable& results);

    /// Writes every figure into folder (created when needed) in the given formats (FigureExport::Format);
    /// returns the files written.
    static QStringList exportAll(const core::ResultsTable& results, const QString& folder, int formats,
                                 QSize pngSize = {1200, 800});
};

} // namespace dtf::ui
