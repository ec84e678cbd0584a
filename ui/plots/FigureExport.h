// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

namespace dtf::ui {

class Figure;

/// Writes a figure as PNG (at a chosen pixel size), PDF and SVG (vector, at the same size in points), with
/// its data as CSV beside them: `base`.png, `base`.pdf, `base`.svg, `base`.csv. Each file is written to a
/// temporary name first and renamed, so a failed or killed export leaves no half-written figure.
class FigureExport {
public:
    enum Format { Png = 1, Pdf = 2, Svg = 4, Csv = 8 };
    /// "png,pdf,svg" (any order; csv is always added); throws std::invalid_argument naming an unknown one.
    static int parseFormats(const QString& list);

    /// Returns the files written; throws std::runtime_error naming the file that could not be written.
    static QStringList write(Figure& figure, const QString& base, int formats, QSize size = {1200, 800});
};

} // namespace dtf::ui
