// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DesignMethod.h"
#include "core/experiment/ResultsTable.h"

#include <QString>
#include <qcustomplot.h>

namespace dtf::ui {

/// A figure of the paper: a QCustomPlot that also knows its data as CSV, so that every figure exported
/// comes with the numbers behind it (FigureExport).
class Figure : public QCustomPlot {
    Q_OBJECT
public:
    using QCustomPlot::QCustomPlot;
    /// The data drawn, as CSV with a header line.
    virtual QString csv() const = 0;
    /// The figure's title, also drawn at its top.
    QString title() const { return title_; }
    /// What the tooltip says with the mouse at `pos` (widget pixels): the point named nearest to it within
    /// a few pixels, else the area it is in (a box of a box plot), else nothing.
    QString toolTipAt(const QPointF& pos) const;

protected:
    /// Adds the title row above the axes.
    void setTitle(const QString& title);
    /// Names a point drawn at (x, y) of the figure's axes (xAxis, yAxis unless given), for the tooltip.
    void addPointTip(double x, double y, const QString& text, QCPAxis* keyAxis = nullptr,
                     QCPAxis* valueAxis = nullptr);
    /// Names an area (x0..x1, y0..y1) of the axes, for the tooltip where no point is near.
    void addAreaTip(QCPRange x, QCPRange y, const QString& text);
    void clearTips();
    bool event(QEvent* e) override;

private:
    struct Tip {
        QCPAxis *keyAxis, *valueAxis;
        double x, y;
        QString text;
    };
    struct AreaTip {
        QCPRange x, y;
        QString text;
    };
    QString title_;
    std::vector<Tip> tips_;
    std::vector<AreaTip> areaTips_;
};

/// One colour and one marker per design method, the same in every figure; a warm-started variant of a
/// method has a colour and marker of its own.
QColor methodColour(core::DesignMethod m);
QCPScatterStyle::ScatterShape methodMarker(core::DesignMethod m);
QString methodName(core::DesignMethod m);
QColor variantColour(const core::DesignVariant& v);
QCPScatterStyle::ScatterShape variantMarker(const core::DesignVariant& v);

/// Quotes a CSV field when it needs it.
QString csvField(const QString& s);

} // namespace dtf::ui
