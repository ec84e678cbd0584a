// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QSize>
#include <QSizeF>
#include <QString>
#include <QStringList>

namespace dtf::ui {

class Figure;

/// Writes a figure as PNG (at a chosen pixel size), SVG (vector, at the same size), PDF (a page of its own:
/// the figure's shape at a print width, 180 mm by default, the width of a two-column page's figure*), with
/// its data as CSV beside them: `base`.png, `base`.pdf, `base`.svg, `base`.csv. Each file is written to a
/// temporary name first and renamed, so a failed or killed export leaves no half-written figure.
class FigureExport {
public:
    enum Format { Png = 1, Pdf = 2, Svg = 4, Csv = 8 };
    /// "png,pdf,svg" (any order; csv is always added); throws std::invalid_argument naming an unknown one.
    static int parseFormats(const QString& list);

    /// The PDF's print width unless told.
    static constexpr double kPdfWidthMm = 180.0;
    /// The PDF page of a figure of `size` pixels printed `widthMm` wide, in points (1/72 in).
    static QSizeF pdfPageSize(QSize size, double widthMm = kPdfWidthMm);

    /// Returns the files written; throws std::runtime_error naming the file that could not be written.
    static QStringList write(Figure& figure, const QString& base, int formats, QSize size = {1200, 800},
                             double pdfWidthMm = kPdfWidthMm);
};

} // namespace dtf::ui
