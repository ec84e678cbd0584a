// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/experiment/ResultsTable.h"

#include <qcustomplot.h>

#include <map>

namespace dtf::ui {

/// QCustomPlot's box plot with notches, which the library does not draw: the box narrows to half its width
/// at the median, from median - 1.58 IQR / sqrt(n) to median + 1.58 IQR / sqrt(n)
/// (core::BoxStatistics), as the paper's figures and ggplot2 draw them.
class NotchedBoxPlot : public QCPStatisticalBox {
    Q_OBJECT
public:
    NotchedBoxPlot(QCPAxis* keyAxis, QCPAxis* valueAxis);

    /// One box at `key` from the statistics of a sample.
    void addBox(double key, const core::BoxStatistics& s);
    /// The notch of the box at key (low, high); (0, 0) when there is none.
    std::pair<double, double> notch(double key) const;

protected:
    void drawStatisticalBox(QCPPainter* painter, QCPStatisticalBoxDataContainer::const_iterator it,
                            const QCPScatterStyle& outlierStyle) const override;

private:
    std::map<double, std::pair<double, double>> notches_;
};

} // namespace dtf::ui
