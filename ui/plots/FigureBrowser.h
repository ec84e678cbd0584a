// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/plots/ExperimentFigures.h"

#include <QWidget>

class QLabel;
class QListWidget;
class QSpinBox;
class QStackedWidget;

class QPushButton;

namespace dtf::ui {

/// The figures of an experiment folder (dtf experiment --out, or the GUI's): a list on the left, the figure
/// on the right, and export of the one shown or of all, as PNG of a chosen size, PDF, SVG and CSV (the same
/// code as `dtf figures`).
class FigureBrowser : public QWidget {
    Q_OBJECT
public:
    explicit FigureBrowser(QWidget* parent = nullptr);

    /// The bundled missions: a design of the bundled mission of a name is labelled by the name alone, one
    /// of another mission of that name "NAME (edited k)".
    void setBundledMissions(const QString& folder) { bundled_ = folder; }
    /// Reads the finished runs of an experiment folder or under any folder (or a results.json file); false
    /// (with the reason shown) when it cannot. Designs are grouped by their mission's content, and a design
    /// found twice counts once, with a warning naming both folders.
    bool openExperiment(const QString& folder);
    /// What reading the runs found wrong but could go on without.
    QStringList warnings() const;
    int figureCount() const { return static_cast<int>(items_.size()); }
    Figure* figure(int i) const;
    QString figureName(int i) const;
    void showFigure(int i);
    QStringList exportCurrent(const QString& folder, int formats);
    QStringList exportAll(const QString& folder, int formats);
    QString message() const;

signals:
    void statusMessage(const QString& text, int timeoutMs = 0);

private:
    QString bundled_;
    core::ResultsTable results_;
    std::vector<ExperimentFigures::Item> items_;
    QListWidget* list_;
    QStackedWidget* stack_;
    QLabel* message_;
    QSpinBox *width_, *height_;
    std::vector<QPushButton*> exportButtons_; ///< enabled while figures are shown
};

} // namespace dtf::ui
