// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/design/DesignResult.h"

#include <QWidget>

#include <memory>

class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace dtf::ui {

class EvaluationJob;
struct SeedScores;
class SeedStripPlot;

/// "Evaluate…" of a finished run: its controller scored on N more seeds (100 unless told) in the
/// background (EvaluationJob), with progress and cancel; then d of each sub-mission and L2 as `dtf evaluate`
/// gives them for those seeds, their spread over the seeds, and the per-seed values as a strip plot
/// beside the design's own score. The first seed is the design's score's, so the first runs are the very
/// simulations its score ran.
class EvaluationPanel : public QWidget {
    Q_OBJECT
public:
    explicit EvaluationPanel(QWidget* parent = nullptr);
    ~EvaluationPanel() override;

    /// The run evaluated next (a finished run's folder; anything else disables Evaluate). Shows its last
    /// evaluation here, if any.
    void setRun(const QString& folder);
    QString run() const { return folder_; }
    void setThreads(int threads) { threads_ = threads; }
    void setSeedCount(int n);
    int seedCount() const;

    /// Starts scoring the run on seedCount() seeds; false (with why) when it cannot.
    bool evaluate();
    void cancel();
    bool isBusy() const;

    /// The last evaluation's scores (nullptr before one finishes), its text, and the strip plot.
    const SeedScores* scores() const;
    QString resultText() const;
    SeedStripPlot* plot() const { return plot_; }
    QProgressBar* progressBar() const { return progress_; }
    QPushButton* evaluateButton() const { return evaluate_; }
    QPushButton* cancelButton() const { return cancel_; }

signals:
    /// completed: scores() holds the result.
    void evaluationFinished(const QString& folder, bool completed);

private:
    void finished(bool completed, const QString& message);
    void show(const SeedScores& s);

    QString folder_;
    int threads_ = 0;
    core::DesignScore own_;
    std::unique_ptr<EvaluationJob> job_;
    std::unique_ptr<SeedScores> scores_;
    QString scoresFolder_;
    QString plain_; ///< the scores shown, as plain text
    QSpinBox* seeds_;
    QPushButton *evaluate_, *cancel_;
    QProgressBar* progress_;
    QLabel* text_;
    SeedStripPlot* plot_;
};

} // namespace dtf::ui
