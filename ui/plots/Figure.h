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

protected:
    /// Adds the title row above the axes.
    void setTitle(const QString& title);

private:
    QString title_;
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
