// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/RunPanel.h"

#include "base/Duration.h"
#include "core/design/DemonstrationDesign.h"
#include "core/design/ManualBaseline.h"
#include "ui/document/FileDialogs.h"
#include "ui/document/MissionDocument.h"
#include "ui/plots/ConvergencePlot.h"
#include "ui/runs/DesignJob.h"
#include "ui/runs/DesignQueue.h"
#include "ui/runs/DesignSettingsForm.h"
#include "ui/runs/RunList.h"
#include "ui/runs/RunSummary.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

namespace dtf::ui {

using core::DesignMethod;
using core::DesignSettings;

namespace {
QString duration(double seconds) {
    return QString::fromStdString(base::formatDuration(seconds));
}
} // namespace

RunPanel::RunPanel(QWidget* parent)
    : QWidget(parent), form_(new DesignSettingsForm), queue_(new DesignQueue(this)),
      progress_(new QProgressBar), progressLabel_(new QLabel), message_(new QLabel),
      convergence_(new ConvergencePlot), list_(new RunList), result_(new QPlainTextEdit),
      rootLabel_(new QLabel) {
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
    // The same for messages, in three lines: a long error must not widen the settings column or push
    // what is below it.
    message_->setWordWrap(true);
    message_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    message_->setFixedHeight(3 * message_->fontMetrics().lineSpacing() + 4);

    auto* settingsBox = new QGroupBox(tr("Design"));
    auto* settingsLayout = new QVBoxLayout(settingsBox);
    settingsLayout->addWidget(form_);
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
        const QString d = FileDialogs::folder(this, tr("Runs folder"), runsRoot());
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

    connect(queue_, &DesignQueue::started, this, &RunPanel::watch);
    connect(queue_, &DesignQueue::finished, this, &RunPanel::jobFinished);
    connect(queue_, &DesignQueue::changed, this, [this] {
        cancelButton_->setEnabled(queue_->running() != nullptr);
        refreshList();
    });
}

RunPanel::~RunPanel() {
    delete queue_; // stops and joins the running job while the widgets it reports to still exist
}

void RunPanel::setDocument(MissionDocument* document) {
    if (document_ != nullptr) {
        disconnect(document_, nullptr, this, nullptr);
    }
    document_ = document;
    startButton_->setEnabled(document_ != nullptr);
    if (document_ != nullptr) {
        // A label renamed, a sub-mission added or the file saved elsewhere: the baseline may be there or not.
        connect(document_, &MissionDocument::subMissionsChanged, this, [this] { updateMethods(); });
        connect(document_, &MissionDocument::filePathChanged, this, [this] { updateMethods(); });
        connect(document_, &QObject::destroyed, this, [this] { document_ = nullptr; });
    }
    updateMethods();
}

void RunPanel::updateMethods() {
    const std::string problem =
        document_ != nullptr
            ? core::manualBaselineProblem(document_->mission(), document_->filePath().toStdString())
            : std::string();
    form_->setUnavailable(DesignMethod::Manual, QString::fromStdString(problem));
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
    DesignSettings s = form_->settings();
    if (document_ != nullptr) {
        s.missionPath = document_->filePath().toStdString();
        // The manual baseline's machines: beside the mission file, else the bundled ones (found when the
        // run is created, core::baselineFolderFor).
        s.baselineFolder.clear();
    }
    return s;
}

void RunPanel::setSettings(const DesignSettings& s) {
    form_->setSettings(s);
}

void RunPanel::setThreads(int threads) {
    form_->setThreads(threads);
}

QString RunPanel::start() {
    if (document_ == nullptr) {
        showMessage(tr("Open a mission first."), true);
        return {};
    }
    // A method that cannot play the mission is refused before any question about saving: it would be refused
    // after it too (beside the file is one more place for the baseline, never one less).
    if (settings().method == DesignMethod::Manual) {
        if (const std::string p =
                core::manualBaselineProblem(document_->mission(), document_->filePath().toStdString());
            !p.empty()) {
            showMessage(QString::fromStdString(p), true);
            return {};
        }
    }
    bool edited = document_->isModified();
    if (edited && askUnsaved_) {
        switch (askUnsaved_()) {
        case UnsavedEdits::Cancel:
            showMessage(tr("Not started: the mission has unsaved edits."), false);
            return {};
        case UnsavedEdits::Save:
            if (!save_ || !save_()) {
                showMessage(tr("Not started: the mission was not saved."), true);
                return {};
            }
            edited = document_->isModified();
            break;
        case UnsavedEdits::RunEdited:
            break;
        }
    }
    DesignSettings s = settings();
    if (edited) {
        s.missionPath.clear(); // the edits are no file's content: the run keeps them in its own folder
    }
    try {
        s.check(document_->mission());
    } catch (const std::exception& e) {
        showMessage(QString::fromUtf8(e.what()), true);
        return {};
    }
    if (s.method == DesignMethod::Manual) { // refused here in the words dtf design refuses it with
        if (const std::string p = core::manualBaselineProblem(document_->mission(), s.missionPath);
            !p.empty()) {
            showMessage(QString::fromStdString(p), true);
            return {};
        }
    }
    const QString folder = queue_->freeFolder(runsRoot(), document_->mission().name, s.method, s.seed);
    auto job = std::make_unique<DesignJob>(folder, s, document_->mission(), form_->threads());
    showMessage(tr("Queued %1").arg(job->label()), false);
    queue_->add(std::move(job));
    return folder;
}

bool RunPanel::resume(const QString& folder) {
    if (folder.isEmpty() || list_->state(folder) != QLatin1String("stopped")) {
        showMessage(tr("Select a stopped run to resume."), true);
        return false;
    }
    queue_->add(std::make_unique<DesignJob>(folder, form_->threads()));
    return true;
}

void RunPanel::stopAll() {
    queue_->stopAll();
}

void RunPanel::cancel() {
    if (queue_->cancel()) {
        progressLabel_->setText(tr("Stopping at the next race step…"));
    }
}

bool RunPanel::isBusy() const {
    return queue_->isBusy();
}

void RunPanel::watch(DesignJob* job) {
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
}

void RunPanel::jobFinished(const QString& folder, const QString& label, bool completed,
                           const QString& message) {
    progressLabel_->setText(completed ? tr("%1: finished, %2").arg(label, message)
                                      : tr("%1: %2").arg(label, message));
    if (completed) {
        progress_->setValue(1000);
    }
    showMessage(completed ? tr("Finished %1: %2").arg(label, message) : tr("%1: %2").arg(label, message),
                false);
    openRun(folder); // before the next job takes the convergence plot
    refreshList();
    list_->selectFolder(folder);
    emit runFinished(folder, completed);
}

void RunPanel::refreshList() {
    list_->refresh(queue_->runningFolders(), queue_->queuedFolders());
}

void RunPanel::openRun(const QString& folder) {
    const core::RunFolder run(folder.toStdString());
    // The iterations so far (a run being written, or a broken record, shows what can be read).
    std::vector<core::IterationRecord> its;
    try {
        its = run.iterations();
    } catch (const std::exception&) {
    }
    if (queue_->running() == nullptr || queue_->running()->folder() != folder) {
        convergence_->reset(QDir(runsRoot()).relativeFilePath(folder));
        convergence_->setIterations(its);
    }
    result_->setPlainText(runSummary(run));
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
    message_->setToolTip(text);
    message_->setStyleSheet(error ? QStringLiteral("color: #b00020") : QString());
    emit statusMessage(text, error ? 0 : 5000);
}

} // namespace dtf::ui
