// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/FigureBrowser.h"

#include "ui/document/FileDialogs.h"
#include "ui/plots/Figure.h"
#include "ui/plots/FigureExport.h"

#include <QDir>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace dtf::ui {

FigureBrowser::FigureBrowser(QWidget* parent)
    : QWidget(parent), list_(new QListWidget), stack_(new QStackedWidget), message_(new QLabel),
      width_(new QSpinBox), height_(new QSpinBox) {
    auto* open = new QPushButton(tr("Open experiment…"));
    connect(open, &QPushButton::clicked, this, [this] {
        const QString d = FileDialogs::folder(this, tr("Experiment folder (holds results.json)"), QString());
        if (!d.isEmpty()) {
            openExperiment(d);
        }
    });
    width_->setRange(16, 20000);
    width_->setValue(1200);
    height_->setRange(16, 20000);
    height_->setValue(800);
    const int all = FigureExport::Png | FigureExport::Pdf | FigureExport::Svg | FigureExport::Csv;
    auto* exportOne = new QPushButton(tr("Export figure…"));
    auto* exportAllButton = new QPushButton(tr("Export all figures…"));
    exportOne->setObjectName(QStringLiteral("exportFigure"));
    exportAllButton->setObjectName(QStringLiteral("exportAllFigures"));
    // Nothing to export until figures are shown.
    exportOne->setEnabled(false);
    exportAllButton->setEnabled(false);
    exportButtons_ = {exportOne, exportAllButton};
    const auto ask = [this] { return FileDialogs::folder(this, tr("Export into folder"), QString()); };
    connect(exportOne, &QPushButton::clicked, this, [this, ask, all] {
        if (const QString d = ask(); !d.isEmpty()) {
            exportCurrent(d, all);
        }
    });
    connect(exportAllButton, &QPushButton::clicked, this, [this, ask, all] {
        if (const QString d = ask(); !d.isEmpty()) {
            exportAll(d, all);
        }
    });
    auto* top = new QHBoxLayout;
    top->addWidget(open);
    top->addStretch(1);
    auto* size = new QLabel(tr("PNG size:"));
    size->setToolTip(
        tr("The PNG's pixels (and the SVG's size); the PDF is a page of its own, the figure's shape "
           "%1 mm wide")
            .arg(FigureExport::kPdfWidthMm));
    top->addWidget(size);
    top->addWidget(width_);
    top->addWidget(new QLabel(QStringLiteral("×")));
    top->addWidget(height_);
    top->addWidget(exportOne);
    top->addWidget(exportAllButton);
    auto* body = new QHBoxLayout;
    list_->setMaximumWidth(220);
    body->addWidget(list_);
    body->addWidget(stack_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addLayout(body, 1);
    message_->setWordWrap(true);
    message_->setText(tr("Open an experiment folder (dtf experiment --out DIR) to see its figures."));
    layout->addWidget(message_);
    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) { showFigure(row); });
}

bool FigureBrowser::openExperiment(const QString& folder) {
    try {
        results_ = core::ResultsTable::load(folder.toStdString(), bundled_.toStdString());
    } catch (const std::exception& e) {
        message_->setText(QString::fromUtf8(e.what()));
        emit statusMessage(message_->text(), 0);
        return false;
    }
    list_->clear();
    while (stack_->count() > 0) {
        stack_->removeWidget(stack_->widget(0));
    }
    items_ = ExperimentFigures::build(results_);
    for (auto& item : items_) {
        list_->addItem(item.name);
        stack_->addWidget(item.figure.get());
    }
    for (QPushButton* b : exportButtons_) {
        b->setEnabled(!items_.empty());
    }
    const std::size_t designs = results_.designs().size(), missions = results_.missions().size();
    QString text = tr("%1: %2 of %3")
                       .arg(folder, designs == 1 ? tr("1 design") : tr("%1 designs").arg(designs),
                            missions == 1 ? tr("1 mission") : tr("%1 missions").arg(missions));
    for (const QString& w : warnings()) {
        text += QStringLiteral("\n") + tr("Warning: %1").arg(w);
    }
    message_->setText(text);
    list_->setCurrentRow(0);
    return true;
}

Figure* FigureBrowser::figure(int i) const {
    return i >= 0 && i < figureCount() ? items_[static_cast<std::size_t>(i)].figure.get() : nullptr;
}

QString FigureBrowser::figureName(int i) const {
    return i >= 0 && i < figureCount() ? items_[static_cast<std::size_t>(i)].name : QString();
}

void FigureBrowser::showFigure(int i) {
    if (figure(i) != nullptr && list_->currentRow() != i) {
        list_->setCurrentRow(i); // which comes back here through currentRowChanged
        return;
    }
    if (Figure* f = figure(i)) {
        stack_->setCurrentWidget(f);
        f->replot();
    }
}

QStringList FigureBrowser::exportCurrent(const QString& folder, int formats) {
    const int i = list_->currentRow();
    if (figure(i) == nullptr) {
        return {};
    }
    try {
        QDir().mkpath(folder);
        const QStringList files = FigureExport::write(*figure(i), QDir(folder).filePath(figureName(i)),
                                                      formats, QSize(width_->value(), height_->value()));
        message_->setText(tr("Wrote %1").arg(files.join(QStringLiteral(", "))));
        return files;
    } catch (const std::exception& e) {
        message_->setText(QString::fromUtf8(e.what()));
        return {};
    }
}

QStringList FigureBrowser::exportAll(const QString& folder, int formats) {
    try {
        const QStringList files =
            ExperimentFigures::exportAll(results_, folder, formats, QSize(width_->value(), height_->value()));
        message_->setText(tr("Wrote %1 files to %2").arg(files.size()).arg(folder));
        return files;
    } catch (const std::exception& e) {
        message_->setText(QString::fromUtf8(e.what()));
        return {};
    }
}

QStringList FigureBrowser::warnings() const {
    QStringList out;
    for (const std::string& w : results_.warnings()) {
        out << QString::fromStdString(w);
    }
    return out;
}

QString FigureBrowser::message() const {
    return message_->text();
}

} // namespace dtf::ui
