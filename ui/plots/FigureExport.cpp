// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/FigureExport.h"

#include "ui/plots/Figure.h"

#include <QFile>
#include <QSaveFile>
#include <QSvgGenerator>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace dtf::ui {

int FigureExport::parseFormats(const QString& list) {
    int formats = Csv;
    for (const QString& f : list.split(',', Qt::SkipEmptyParts)) {
        const QString k = f.trimmed().toLower();
        if (k == QLatin1String("png")) {
            formats |= Png;
        } else if (k == QLatin1String("pdf")) {
            formats |= Pdf;
        } else if (k == QLatin1String("svg")) {
            formats |= Svg;
        } else if (k != QLatin1String("csv")) {
            throw std::invalid_argument("unknown figure format '" + k.toStdString() + "' (png, pdf, svg)");
        }
    }
    return formats;
}

namespace {
/// Renames the finished temporary file over the target, or says which file failed.
void commit(const QString& temporary, const QString& target, bool written) {
    std::error_code ec;
    if (written) {
        // rename(2) replaces an existing figure in one step: never a moment without one.
        std::filesystem::rename(temporary.toStdString(), target.toStdString(), ec);
    }
    if (!written || ec) {
        QFile::remove(temporary);
        throw std::runtime_error("cannot write " + target.toStdString() +
                                 (ec ? ": " + ec.message() : std::string()));
    }
}
} // namespace

QSizeF FigureExport::pdfPageSize(QSize size, double widthMm) {
    const double width = widthMm / 25.4 * 72.0;
    return {width, width * size.height() / std::max(1, size.width())};
}

QStringList FigureExport::write(Figure& figure, const QString& base, int formats, QSize size,
                                double pdfWidthMm) {
    QStringList out;
    const int w = size.width(), h = size.height();
    if (formats & Png) {
        const QString target = base + QStringLiteral(".png");
        const QString part = target + QStringLiteral(".part");
        commit(part, target, figure.saveRastered(part, w, h, 1.0, "PNG"));
        out << target;
    }
    if (formats & Pdf) {
        const QString target = base + QStringLiteral(".pdf");
        const QString part = target + QStringLiteral(".part");
        // Laid out on the page in points, so that its 8- to 11-point text prints at that size.
        const QSizeF page = pdfPageSize(size, pdfWidthMm);
        commit(part, target,
               figure.savePdf(part, qRound(page.width()), qRound(page.height()), QCP::epNoCosmetic,
                              QStringLiteral("DTF Studio"), figure.title()));
        out << target;
    }
    if (formats & Svg) {
        const QString target = base + QStringLiteral(".svg");
        const QString part = target + QStringLiteral(".part");
        {
            QSvgGenerator svg;
            svg.setFileName(part);
            svg.setSize(QSize(w, h));
            svg.setViewBox(QRect(0, 0, w, h));
            svg.setTitle(figure.title());
            svg.setDescription(QStringLiteral("DTF Studio"));
            QCPPainter painter;
            if (!painter.begin(&svg)) {
                throw std::runtime_error("cannot write " + target.toStdString());
            }
            figure.toPainter(&painter, w, h);
            painter.end();
        }
        commit(part, target, QFile::exists(part));
        out << target;
    }
    if (formats & Csv) {
        const QString target = base + QStringLiteral(".csv");
        QSaveFile f(target);
        const QByteArray data = figure.csv().toUtf8();
        if (!f.open(QIODevice::WriteOnly) || f.write(data) != data.size() || !f.commit()) {
            throw std::runtime_error("cannot write " + target.toStdString());
        }
        out << target;
    }
    return out;
}

} // namespace dtf::ui
