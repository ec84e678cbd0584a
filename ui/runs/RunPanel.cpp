// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/RunPanel.h"

#include "base/Duration.h"
#include "core/design/DemonstrationDesign.h"
#include "core/experiment/ExperimentProtocol.h"
#include "ui/editor/MissionDocument.h"
#include "ui/plots/ConvergencePlot.h"
#include "ui/runs/DesignJob.h"
#include "ui/runs/RunList.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>

#include <thread>

namespace dtf::ui {

using core::DesignMethod;
using core::DesignSettings;

namespace {
QString duration(double seconds) {
    return QString::fromStdString(base::formatDuration(seconds));
}

QSpinBox* spin(int lo, int hi, int value, const QString& tip) {
    auto* s = new QSpinBox;
    s->setRange(lo, hi);
    s->setValue(value);
    s->setGroupSeparatorShown(true);
    s->setToolTip(tip);
    return s;
}
} // namespace

RunPanel::RunPanel(QWidget* parent)
    : QWidget(parent), method_(new QComboBox), progress_(new QProgressBar), progressLabel_(new QLabel),
      message_(new QLabel), convergence_(new ConvergencePlot), list_(new RunList),
      result_(new QPlainTextEdit), rootLabel_(new QLabel) {
    for (DesignMethod m :
         {DesignMethod::Mo, DesignMethod::TwoSo, DesignMethod::MoRank, DesignMethod::Manual}) {
        method_->addItem(QString::fromUtf8(core::methodLabel(m).data()), static_cast<int>(m));
    }
    iterations_ = spin(1, 100, 15, tr("Apprenticeship-learning iterations, each one Iterated F-race"));
    budget_ = spin(1, 100'000'000, 100'000, tr("Experiments (simulations) per race"));
    raceIterations_ = spin(0, 100, 0, tr("irace's nbIterations; 0: irace's default for the space"));
    raceIterations_->setSpecialValueText(tr("irace's default"));
    seed_ = spin(0, 2'000'000'000, 1, tr("The same seed gives the same design, on any number of threads"));
    threads_ = spin(1, 4096, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())),
                    tr("Simulations in parallel"));
    estimationRuns_ = spin(1, 1000, 10, tr("Simulations per estimate of the feature means"));
    scoreRuns_ = spin(1, 1000, 10, tr("Fresh-seed simulations that score the final controller"));

    auto* form = new QFormLayout;
    form->addRow(tr("Method:"), method_);
    form->addRow(tr("Iterations:"), iterations_);
    form->addRow(tr("Budget per race:"), budget_);
    form->addRow(tr("Race iterations:"), raceIterations_);
    form->addRow(tr("Seed:"), seed_);
    form->addRow(tr("Threads:"), threads_);
    form->addRow(tr("Estimation runs:"), estimationRuns_);
    form->addRow(tr("Score runs:"), scoreRuns_);
    auto* presets = new QHBoxLayout;
    for (const char* name : {"smoke", "quick", "paper"}) {
        auto* b = new QPushButton(QString::fromLatin1(name));
        b->setToolTip(tr("The budgets of the %1 protocol").arg(QString::fromLatin1(name)));
        connect(b, &QPushButton::clicked, this, [this, name] { applyPreset(QString::fromLatin1(name)); });
        presets->addWidget(b);
    }
    form->addRow(tr("Presets:"), presets);

    startButton_ = new QPushButton(tr("Start design"));
    startButton_->setDefault(true);
    cancelButton_ = new QPushButton(tr("Cancel"));
    cancelButton_->setToolTip(tr("Stop at the next race step; what is done stays and can be resumed"));
    resumeButton_ = new QPushButton(tr("Resume selected"));
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(startButton_);
    buttons->addWidget(cancelButton_);
    buttons->addWidget(resumeButton_);
    connect(startButton_, &QPushButton::clicked, this, [this] { start(); });
    connect(cancelButton_, &QPushButton::clicked, this, [this] { cancel(); });
    connect(resumeButton_, &QPushButton::clicked, this, [this] { resume(list_->selectedFolder()); });

    progress_->setRange(0, 1000);
    progress_->setValue(0);
    progress_->setFormat(QStringLiteral("%p%"));
    progressLabel_->setText(tr("Idle"));
    // A new progress line several times a second must not lay the panel out again each time: a fixed room
    // of two lines, into which it wraps when the panel is narrow.
    progressLabel_->setWordWrap(true);
    progressLabel_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    progressLabel_->setFixedHeight(2 * progressLabel_->fontMetrics().lineSpacing() + 4);
    message_->setWordWrap(true);

    auto* settingsBox = new QGroupBox(tr("Design"));
    auto* settingsLayout = new QVBoxLayout(settingsBox);
    settingsLayout->addLayout(form);
    settingsLayout->addLayout(buttons);
    settingsLayout->addWidget(progress_);
    settingsLayout->addWidget(progressLabel_);
    settingsLayout->addWidget(message_);
    settingsLayout->addStretch(1);

    auto* runsBox = new QGroupBox(tr("Runs"));
    auto* runsLayout = new QVBoxLayout(runsBox);
    auto* rootRow = new QHBoxLayout;
    rootLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* change = new QPushButton(tr("Folder…"));
    connect(change, &QPushButton::clicked, this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, tr("Runs folder"), runsRoot());
        if (!d.isEmpty()) {
            setRunsRoot(d);
        }
    });
    auto* refresh = new QPushButton(tr("Refresh"));
    connect(refresh, &QPushButton::clicked, this, [this] { refreshList(); });
    rootRow->addWidget(rootLabel_, 1);
    rootRow->addWidget(change);
    rootRow->addWidget(refresh);
    runsLayout->addLayout(rootRow);
    runsLayout->addWidget(list_, 1);
    auto* showRow = new QHBoxLayout;
    auto* replay = new QPushButton(tr("Replay"));
    auto* controller = new QPushButton(tr("Controller"));
    replay->setToolTip(tr("Re-simulate the selected run's controller and play it"));
    controller->setToolTip(tr("The selected run's state diagram and AutoMoDe string"));
    connect(replay, &QPushButton::clicked, this, [this] {
        if (list_->state(list_->selectedFolder()) == QLatin1String("finished")) {
            emit replayRequested(list_->selectedFolder());
        }
    });
    connect(controller, &QPushButton::clicked, this, [this] {
        if (list_->state(list_->selectedFolder()) == QLatin1String("finished")) {
            emit controllerRequested(list_->selectedFolder());
        }
    });
    showRow->addStretch(1);
    showRow->addWidget(replay);
    showRow->addWidget(controller);
    runsLayout->addLayout(showRow);
    result_->setReadOnly(true);
    result_->setMaximumHeight(140);
    runsLayout->addWidget(result_);
    connect(list_, &RunList::runActivated, this, [this](const QString& f) { openRun(f); });
    connect(list_, &QTreeWidget::currentItemChanged, this, [this] {
        const QString f = list_->selectedFolder();
        resumeButton_->setEnabled(!f.isEmpty() && list_->state(f) == QLatin1String("stopped"));
    });

    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(convergence_);
    right->addWidget(runsBox);
    convergence_->setMinimumHeight(220);
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(settingsBox);
    layout->addWidget(right, 1);
    cancelButton_->setEnabled(false);
    resumeButton_->setEnabled(false);
}

RunPanel::~RunPanel() {
    queue_.clear();
    running_.reset(); // stops and joins
}

void RunPanel::setDocument(MissionDocument* document) {
    document_ = document;
    startButton_->setEnabled(document_ != nullptr);
}

void RunPanel::setRunsRoot(const QString& folder) {
    QDir().mkpath(folder);
    list_->setRoot(folder);
    rootLabel_->setText(tr("Runs folder: %1").arg(list_->root()));
    refreshList();
}

QString RunPanel::runsRoot() const {
    return list_->root();
}

DesignSettings RunPanel::settings() const {
    DesignSettings s;
    s.method = static_cast<DesignMethod>(method_->currentData().toInt());
    s.budget.iterations = iterations_->value();
    s.budget.experimentsPerRace = budget_->value();
    s.budget.raceIterations = raceIterations_->value();
    s.seed = static_cast<std::uint64_t>(seed_->value());
    s.budget.estimationRuns = estimationRuns_->value();
    s.budget.scoreRuns = scoreRuns_->value();
    if (document_ != nullptr) {
        s.missionPath = document_->filePath().toStdString();
        // The manual baseline's machines are found beside the mission file.
        s.baselineFolder =
            document_->filePath().isEmpty()
                ? std::string()
                : (QFileInfo(document_->filePath()).absolutePath() + QStringLiteral("/baseline"))
                      .toStdString();
    }
    return s;
}

void RunPanel::setSettings(const DesignSettings& s) {
    method_->setCurrentIndex(method_->findData(static_cast<int>(s.method)));
    iterations_->setValue(s.budget.iterations);
    budget_->setValue(static_cast<int>(s.budget.experimentsPerRace));
    raceIterations_->setValue(s.budget.raceIterations);
    seed_->setValue(static_cast<int>(s.seed));
    estimationRuns_->setValue(s.budget.estimationRuns);
    scoreRuns_->setValue(s.budget.scoreRuns);
}

void RunPanel::setThreads(int threads) {
    threads_->setValue(threads);
}

void RunPanel::applyPreset(const QString& name) {
    const auto budget = core::DesignBudget::named(name.toStdString());
    if (!budget) {
        return;
    }
    DesignSettings s = settings();
    s.budget = *budget;
    setSettings(s);
}

QString RunPanel::start() {
    if (document_ == nullptr) {
        showMessage(tr("Open a mission first."), true);
        return {};
    }
    const DesignSettings s = settings();
    try {
        s.check(document_->mission());
    } catch (const std::exception& e) {
        showMessage(QString::fromUtf8(e.what()), true);
        return {};
    }
    // runs/<mission>/<method>-seed<seed>, with -2, -3 ... when taken; the mission's name made safe as a
    // folder name (it is free text, and may be empty).
    QString missionName = QString::fromStdString(document_->mission().name);
    missionName.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_.-]")), QStringLiteral("_"));
    if (missionName.isEmpty() || missionName.startsWith('.')) {
        missionName.prepend(QStringLiteral("mission"));
    }
    const QString base =
        QDir(runsRoot())
            .filePath(QStringLiteral("%1/%2-seed%3")
                          .arg(missionName, QString::fromUtf8(core::methodKey(s.method).data()))
                          .arg(s.seed));
    QString folder = base;
    const auto taken = [this](const QString& f) {
        if (QDir(f).exists() && !QDir(f).isEmpty()) {
            return true;
        }
        for (const auto& j : queue_) {
            if (j->folder() == f) {
                return true;
            }
        }
        return running_ && running_->folder() == f;
    };
    for (int n = 2; taken(folder); ++n) {
        folder = base + QStringLiteral("-%1").arg(n);
    }
    queue_.push_back(std::make_unique<DesignJob>(folder, s, document_->mission(), threads_->value()));
    showMessage(tr("Queued %1").arg(queue_.back()->label()), false);
    startNext();
    refreshList();
    return folder;
}

bool RunPanel::resume(const QString& folder) {
    if (folder.isEmpty() || list_->state(folder) != QLatin1String("stopped")) {
        showMessage(tr("Select a stopped run to resume."), true);
        return false;
    }
    queue_.push_back(std::make_unique<DesignJob>(folder, threads_->value()));
    startNext();
    refreshList();
    return true;
}

void RunPanel::stopAll() {
    queue_.clear();
    if (running_) {
        running_->cancel();
    }
    refreshList();
}

void RunPanel::cancel() {
    if (running_) {
        running_->cancel();
        progressLabel_->setText(tr("Stopping at the next race step…"));
    }
}

bool RunPanel::isBusy() const {
    return running_ != nullptr || !queue_.empty();
}

void RunPanel::startNext() {
    if (running_ || queue_.empty()) {
        cancelButton_->setEnabled(running_ != nullptr);
        return;
    }
    running_ = std::move(queue_.front());
    queue_.pop_front();
    DesignJob* job = running_.get();
    convergence_->reset(job->label());
    progress_->setValue(0);
    progressLabel_->setText(tr("Starting %1…").arg(job->label()));
    connect(job, &DesignJob::progressed, this, [this, listed = false](const core::DesignProgress& p) mutable {
        if (!listed) { // its folder and settings exist now
            listed = true;
            refreshList();
        }
        progress_->setValue(p.budget > 0 ? static_cast<int>(1000.0 * static_cast<double>(p.used) /
                                                            static_cast<double>(p.budget))
                                         : 0);
        progressLabel_->setText(
            tr("%1iteration %2 of %3 · race step %4 · %5 of %6 experiments · %7 elapsed · %8 left")
                .arg(p.loops > 1 ? tr("loop %1 of %2 · ").arg(p.loop).arg(p.loops) : QString())
                .arg(p.iteration)
                .arg(p.iterations)
                .arg(p.race.raceStep)
                .arg(QLocale().toString(p.used), QLocale().toString(p.budget))
                .arg(duration(p.elapsedSeconds),
                     p.estimatedSecondsLeft > 0 ? duration(p.estimatedSecondsLeft) : tr("—")));
    });
    connect(job, &DesignJob::iterationDone, this,
            [this](const core::IterationRecord& it) { convergence_->addIteration(it); });
    connect(job, &DesignJob::finished, this, [this](bool completed, const QString& message) {
        const QString folder = running_->folder();
        const QString label = running_->label();
        // Deleted once this slot returns: the job's thread has ended (it posted this as its last act).
        running_.release()->deleteLater();
        progressLabel_->setText(completed ? tr("%1: finished, %2").arg(label, message)
                                          : tr("%1: %2").arg(label, message));
        if (completed) {
            progress_->setValue(1000);
        }
        showMessage(completed ? tr("Finished %1: %2").arg(label, message) : tr("%1: %2").arg(label, message),
                    false);
        openRun(folder); // before the next job takes the convergence plot
        startNext();
        refreshList();
        list_->selectFolder(folder);
        emit runFinished(folder, completed);
    });
    cancelButton_->setEnabled(true);
    job->start();
}

void RunPanel::refreshList() {
    QStringList running, queued;
    if (running_) {
        running << running_->folder();
    }
    for (const auto& j : queue_) {
        queued << j->folder();
    }
    list_->refresh(running, queued);
}

void RunPanel::openRun(const QString& folder) {
    const nlohmann::json settings = readRunFile(folder, "settings.json");
    const nlohmann::json result = readRunFile(folder, "result.json");
    // The iterations so far (a run being written may end in a line not yet complete: shown up to there).
    std::vector<core::IterationRecord> its;
    try {
        for (const nlohmann::json& j : core::DemonstrationDesign::readIterations(folder.toStdString())) {
            its.push_back(core::IterationRecord::fromJson(j));
        }
    } catch (const nlohmann::json::exception&) {
    }
    if (!running_ || running_->folder() != folder) {
        convergence_->reset(QDir(runsRoot()).relativeFilePath(folder));
        convergence_->setIterations(its);
    }
    QString text = tr("Run %1\n").arg(folder);
    if (settings.is_object()) {
        text += tr("Settings: %1\n").arg(QString::fromStdString(settings.dump()));
    }
    if (result.is_object() && result.contains("score")) {
        QStringList d;
        for (const auto& v : result["score"].value("distances", std::vector<double>{})) {
            d << QString::number(v, 'f', 3);
        }
        text += tr("Score on %1 fresh seeds: L2 %2 (d = %3)\n")
                    .arg(result["score"].value("runs", 0))
                    .arg(result["score"].value("l2", 0.0), 0, 'f', 3)
                    .arg(d.join(QStringLiteral(", ")));
        for (const auto& b : result.value("best", nlohmann::json::array())) {
            text += tr("Loop %1 kept iteration %2: %3\n")
                        .arg(b.value("loop", 1))
                        .arg(b.value("iteration", 0))
                        .arg(QString::fromStdString(b.value("controller", "")));
        }
    } else {
        text += tr("Not finished: %1 iterations so far. Resume it to go on.\n").arg(its.size());
    }
    result_->setPlainText(text);
}

QString RunPanel::progressText() const {
    return progressLabel_->text();
}

QString RunPanel::resultText() const {
    return result_->toPlainText();
}

QString RunPanel::message() const {
    return message_->text();
}

void RunPanel::showMessage(const QString& text, bool error) {
    message_->setText(text);
    message_->setStyleSheet(error ? QStringLiteral("color: #b00020") : QString());
    emit statusMessage(text, error ? 0 : 5000);
}

} // namespace dtf::ui
