// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/EvaluationPanel.h"

#include "core/design/RunFolder.h"
#include "ui/plots/SeedStripPlot.h"
#include "ui/runs/EvaluationJob.h"
#include "ui/runs/SeedScores.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace dtf::ui {

EvaluationPanel::EvaluationPanel(QWidget* parent)
    : QWidget(parent), seeds_(new QSpinBox), evaluate_(new QPushButton(tr("Evaluate"))),
      cancel_(new QPushButton(tr("Cancel"))), progress_(new QProgressBar), text_(new QLabel),
      plot_(new SeedStripPlot) {
    seeds_->setRange(1, 100000);
    seeds_->setValue(100);
    seeds_->setGroupSeparatorShown(true);
    seeds_->setToolTip(
        tr("Simulations, each on its own seed; the first ones are those of the design's score"));
    evaluate_->setToolTip(tr("Score the run's controller on this many seeds, in the background"));
    cancel_->setEnabled(false);
    evaluate_->setEnabled(false);
    progress_->setRange(0, 1);
    progress_->setValue(0);
    progress_->setFormat(QStringLiteral("%v of %m seeds"));
    text_->setWordWrap(true);
    text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    text_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    text_->setText(tr("Select a finished run to score its controller on more seeds."));
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Seeds:")));
    row->addWidget(seeds_);
    row->addWidget(evaluate_);
    row->addWidget(cancel_);
    row->addWidget(progress_, 1);
    auto* body = new QHBoxLayout;
    text_->setTextFormat(Qt::AutoText);
    body->addWidget(text_, 2);
    plot_->setMinimumSize(160, 120);
    body->addWidget(plot_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(row);
    layout->addLayout(body, 1);
    connect(evaluate_, &QPushButton::clicked, this, [this] { evaluate(); });
    connect(cancel_, &QPushButton::clicked, this, [this] { cancel(); });
}

EvaluationPanel::~EvaluationPanel() = default; // the job cancels and joins its thread

void EvaluationPanel::setSeedCount(int n) {
    seeds_->setValue(n);
}

int EvaluationPanel::seedCount() const {
    return seeds_->value();
}

void EvaluationPanel::setRun(const QString& folder) {
    folder_ = folder;
    own_ = {};
    bool finished = false;
    try {
        if (!folder.isEmpty()) {
            own_ = core::RunFolder(folder.toStdString()).result().score;
            finished = true;
        }
    } catch (const std::exception&) { // not finished: nothing to score
    }
    evaluate_->setEnabled(finished && !isBusy());
    if (isBusy()) {
        return; // the evaluation running stays shown
    }
    if (scores_ && scoresFolder_ == folder) {
        show(*scores_);
        return;
    }
    plot_->clear();
    progress_->setValue(0);
    plain_.clear();
    text_->setText(finished ? tr("Evaluate scores this run's controller on %1 seeds from its score's seed %2 "
                                 "(its own score ran %3).")
                                  .arg(seeds_->value())
                                  .arg(own_.seed)
                                  .arg(own_.runs)
                            : tr("Select a finished run to score its controller on more seeds."));
}

bool EvaluationPanel::evaluate() {
    if (isBusy()) {
        return false;
    }
    if (folder_.isEmpty() || own_.runs == 0) {
        text_->setText(tr("Select a finished run to evaluate."));
        return false;
    }
    job_ = std::make_unique<EvaluationJob>(folder_, seeds_->value(), own_.seed, threads_);
    connect(job_.get(), &EvaluationJob::progressed, this, [this](int done, int total) {
        progress_->setRange(0, total);
        progress_->setValue(done);
    });
    connect(job_.get(), &EvaluationJob::finished, this, &EvaluationPanel::finished);
    progress_->setRange(0, seeds_->value());
    progress_->setValue(0);
    evaluate_->setEnabled(false);
    cancel_->setEnabled(true);
    seeds_->setEnabled(false);
    plain_.clear();
    text_->setText(tr("Scoring %1 on %2 seeds…").arg(folder_).arg(seeds_->value()));
    job_->start();
    return true;
}

void EvaluationPanel::cancel() {
    if (job_) {
        job_->cancel();
    }
}

bool EvaluationPanel::isBusy() const {
    return job_ && job_->isRunning();
}

void EvaluationPanel::finished(bool completed, const QString& message) {
    const QString folder = job_->folder();
    if (completed && job_->result()) {
        scores_ = std::make_unique<SeedScores>(*job_->result());
        scoresFolder_ = folder;
    }
    // Deleted once this slot returns: its thread has posted this as its last act.
    job_.release()->deleteLater();
    cancel_->setEnabled(false);
    seeds_->setEnabled(true);
    evaluate_->setEnabled(own_.runs > 0);
    if (completed && scores_ && scoresFolder_ == folder_) {
        show(*scores_);
    } else if (!completed) {
        plain_.clear();
        text_->setText(tr("Not scored: %1").arg(message));
    }
    emit evaluationFinished(folder, completed);
}

void EvaluationPanel::show(const SeedScores& s) {
    const std::size_t n = s.evaluation.seeds.size();
    const auto f = [](double v) { return QString::number(v, 'f', 4); };
    // Plain for copying and tests, a table on screen.
    QString plain = tr("On %1 seeds from seed %2 (dtf evaluate --run … --runs %1 gives the same):\n")
                        .arg(n)
                        .arg(own_.seed);
    QString html =
        tr("<p>On %1 seeds from seed %2, as <tt>dtf evaluate --run … --runs %1</tt> scores it:</p>")
            .arg(n)
            .arg(own_.seed);
    html += tr("<table cellspacing='0' cellpadding='2'><tr><th></th><th align='right'>all</th>"
               "<th align='right'>mean&nbsp;±&nbsp;sd</th><th align='right'>median</th>"
               "<th align='right'>own</th></tr>");
    const auto g = [](double v) { return QString::number(v, 'f', 3); };
    for (std::size_t k = 0; k < s.measures.size(); ++k) {
        const SeedScores::Measure& m = s.measures[k];
        const QString name = QString::fromStdString(m.name);
        const bool isL2 = k + 1 == s.measures.size();
        const double mine = isL2 ? own_.l2 : (k < own_.distances.size() ? own_.distances[k] : -1.0);
        plain += tr("%1 = %2   per seed: mean %3, sd %4; median %5 (quartiles %6 to %7)\n")
                     .arg(name, f(m.pooled), f(m.mean), f(m.sd), f(m.box.median), f(m.box.q1), f(m.box.q3));
        html += QStringLiteral("<tr><td><b>%1</b></td><td align='right'><b>%2</b></td>"
                               "<td align='right'>%3&nbsp;±&nbsp;%4</td><td align='right'>%5</td>"
                               "<td align='right'>%6</td></tr>")
                    .arg(name.toHtmlEscaped().replace(' ', QStringLiteral("&nbsp;")), g(m.pooled), g(m.mean),
                         g(m.sd), g(m.box.median), mine >= 0.0 ? g(mine) : QString());
    }
    html += QStringLiteral("</table>");
    if (own_.runs > 0) {
        plain += tr("The design's own score, on %1 seeds: L2 %2").arg(own_.runs).arg(f(own_.l2));
        html += tr("<p>all: of the runs' mean features, as dtf evaluate prints it; mean, sd, median (and in "
                   "the plot the quartiles): of each seed's run alone; own: the design's score, on the first "
                   "%1 of these seeds.</p>")
                    .arg(own_.runs);
    }
    plain_ = plain;
    text_->setText(html);
    progress_->setRange(0, static_cast<int>(n));
    progress_->setValue(static_cast<int>(n));
    plot_->setScores(s, own_);
}

const SeedScores* EvaluationPanel::scores() const {
    return scores_.get();
}

QString EvaluationPanel::resultText() const {
    return plain_.isEmpty() ? text_->text() : plain_;
}

} // namespace dtf::ui
