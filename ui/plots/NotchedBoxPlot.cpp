// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/NotchedBoxPlot.h"

namespace dtf::ui {

NotchedBoxPlot::NotchedBoxPlot(QCPAxis* keyAxis, QCPAxis* valueAxis) : QCPStatisticalBox(keyAxis, valueAxis) {
}

void NotchedBoxPlot::addBox(double key, const core::BoxStatistics& s) {
    addData(key, s.lowerWhisker, s.q1, s.median, s.q3, s.upperWhisker,
            QVector<double>(s.outliers.begin(), s.outliers.end()));
    notches_[key] = {s.notchLow, s.notchHigh};
}

std::pair<double, double> NotchedBoxPlot::notch(double key) const {
    const auto it = notches_.find(key);
    return it == notches_.end() ? std::pair<double, double>{0.0, 0.0} : it->second;
}

void NotchedBoxPlot::drawStatisticalBox(QCPPainter* painter,
                                        QCPStatisticalBoxDataContainer::const_iterator it,
                                        const QCPScatterStyle& outlierStyle) const {
    const auto n = notches_.find(it->key);
    if (n == notches_.end()) {
        QCPStatisticalBox::drawStatisticalBox(painter, it, outlierStyle);
        return;
    }
    const double k = it->key, w = width();
    const auto at = [this](double key, double value) { return coordsToPixels(key, value); };
    // The notched box, drawn as ggplot2 does: notches may reach beyond the hinges for small samples.
    QPolygonF box;
    box << at(k - w / 2, it->lowerQuartile) << at(k + w / 2, it->lowerQuartile)
        << at(k + w / 2, n->second.first) << at(k + w / 4, it->median) << at(k + w / 2, n->second.second)
        << at(k + w / 2, it->upperQuartile) << at(k - w / 2, it->upperQuartile)
        << at(k - w / 2, n->second.second) << at(k - w / 4, it->median) << at(k - w / 2, n->second.first);
    applyDefaultAntialiasingHint(painter);
    painter->setPen(pen());
    painter->setBrush(brush());
    painter->drawPolygon(box);
    painter->setPen(medianPen());
    painter->drawLine(QLineF(at(k - w / 4, it->median), at(k + w / 4, it->median)));
    painter->setPen(whiskerPen());
    painter->drawLines(getWhiskerBackboneLines(it));
    painter->setPen(whiskerBarPen());
    painter->drawLines(getWhiskerBarLines(it));
    applyScattersAntialiasingHint(painter);
    outlierStyle.applyTo(painter, pen());
    for (double o : it->outliers) {
        outlierStyle.drawShape(painter, at(k, o));
    }
}

} // namespace dtf::ui
