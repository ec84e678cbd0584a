// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/RunPanel.h"

#include "base/Duration.h"
#include "core/design/DemonstrationDesign.h"
#include "core/design/ManualBaseline.h"
#include "ui/document/FileDialogs.h"
#include "ui/document/MissionDocument.h"
#include "ui/document/StudioSettings.h"
#include "ui/plots/ConvergencePlot.h"
#include "ui/runs/DesignJob.h"
#include "ui/runs/DesignQueue.h"
#include "ui/runs/DesignSettingsForm.h"
#include "ui/runs/DurationEstimate.h"
#include "ui/runs/EvaluationPanel.h"
#include "ui/runs/RunList.h"
#include "ui/runs/RunSummary.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

#include <chrono>

namespace dtf::ui {

using core::DesignMethod;
using core::DesignSettings;

namespace {
QString duration(double seconds) {
    return QString::fromStdString(base::formatDuration(seconds));
}

double steadySeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// A design expected to take longer than this asks first.
constexpr double kLongRunSeconds = 3600.0;

/// The states the filter offers, as RunList::state() names them.
const std::vector<std::pair<const char*, const char*>> kStates = {
    {"finished", QT_TRANSLATE_NOOP("RunPanel", "finished")},
    {"stopped", QT_TRANSLATE_NOOP("RunPanel", "stopped")},
    {"failed", QT_TRANSLATE_NOOP("RunPanel", "failed")},
    {"running", QT_TRANSLATE_NOOP("RunPanel", "running")},
    {"queued", QT_TRANSLATE_NOOP("RunPanel", "queued")},
    {"busy", QT_TRANSLATE_NOOP("RunPanel", "in use elsewhere")},
};
} // namespace

RunPanel::RunPanel(QWidget* parent)
    : QWidget(parent), trash_([](const QString& f) { return QFile::moveToTrash(f); }), clock_(steadySeconds),
      form_(new DesignSettingsForm), queue_(new DesignQueue(this)), progress_(new QProgressBar),
      progressLabel_(new QLabel), message_(new QLabel), convergence_(new ConvergencePlot), list_(new RunList),
      result_(new QPlainTextEdit), rootLabel_(new QLabel) {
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
    expected_ = new QLabel;
    expected_->setObjectName(QStringLiteral("expectedDuration"));
    expected_->setWordWrap(true);
    expected_->setToolTip(
        tr("From the CPU time of the latest designs in the runs folder, per experiment of their "
           "budget (timing.json), scaled to these settings and threads"));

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
    expected_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    expected_->setFixedHeight(2 * expected_->fontMetrics().lineSpacing() + 4);

    auto* settingsBox = new QGroupBox(tr("Design"));
    auto* settingsLayout = new QVBoxLayout(settingsBox);
    settingsLayout->addWidget(form_);
    settingsLayout->addLayout(buttons);
    settingsLayout->addWidget(expected_);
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

    // The filter: hundreds of runs narrowed by mission, method and state, or by any text of their row.
    missionFilter_ = new QComboBox;
    methodFilter_ = new QComboBox;
    stateFilter_ = new QComboBox;
    textFilter_ = new QLineEdit;
    missionFilter_->setObjectName(QStringLiteral("missionFilter"));
    methodFilter_->setObjectName(QStringLiteral("methodFilter"));
    stateFilter_->setObjectName(QStringLiteral("stateFilter"));
    textFilter_->setObjectName(QStringLiteral("textFilter"));
    missionFilter_->addItem(tr("All missions"), QString());
    methodFilter_->addItem(tr("All methods"), QString());
    stateFilter_->addItem(tr("Any state"), QString());
    for (const auto& [key, name] : kStates) {
        stateFilter_->addItem(tr(name), QString::fromLatin1(key));
    }
    for (QComboBox* c : {missionFilter_, methodFilter_, stateFilter_}) {
        // As wide as their entries, yet narrower when the window is at its smallest.
        c->setSizeAdjustPolicy(QComboBox::AdjustToContents);
        c->setMinimumWidth(c->fontMetrics().horizontalAdvance(QStringLiteral("DTF-MO")) + 32);
        connect(c, &QComboBox::currentIndexChanged, this, [this] { applyFilter(); });
    }
    textFilter_->setPlaceholderText(tr("Filter by any text…"));
    textFilter_->setClearButtonEnabled(true);
    connect(textFilter_, &QLineEdit::textChanged, this, [this] { applyFilter(); });
    auto* filterRow = new QHBoxLayout;
    filterRow->addWidget(missionFilter_);
    filterRow->addWidget(methodFilter_);
    filterRow->addWidget(stateFilter_);
    filterRow->addWidget(textFilter_, 1);
    runsLayout->addLayout(filterRow);
    runsLayout->addWidget(list_, 1);

    auto* showRow = new QHBoxLayout;
    replayButton_ = new QPushButton(tr("Replay"));
    controllerButton_ = new QPushButton(tr("Controller"));
    evaluateButton_ = new QPushButton(tr("Evaluate…"));
    compareButton_ = new QPushButton(tr("Compare"));
    deleteButton_ = new QPushButton(tr("Delete…"));
    replayButton_->setToolTip(tr("Re-simulate the current run's controller and play it"));
    controllerButton_->setToolTip(tr("The current run's state diagram and AutoMoDe string"));
    evaluateButton_->setToolTip(tr("Score the current run's controller on more seeds, in the background"));
    compareButton_->setToolTip(tr("Compare the two runs selected (Ctrl+click a second one)"));
    deleteButton_->setToolTip(tr("Move the selected runs to the trash (never one running or queued)"));
    connect(replayButton_, &QPushButton::clicked, this, [this] {
        if (list_->state(list_->selectedFolder()) == QLatin1String("finished")) {
            emit replayRequested(list_->selectedFolder());
        }
    });
    connect(controllerButton_, &QPushButton::clicked, this, [this] {
        if (list_->state(list_->selectedFolder()) == QLatin1String("finished")) {
            emit controllerRequested(list_->selectedFolder());
        }
    });
    connect(evaluateButton_, &QPushButton::clicked, this, [this] {
        details_->setCurrentWidget(evaluation_);
        evaluation_->setRun(list_->selectedFolder());
        evaluation_->setThreads(form_->threads());
        evaluation_->evaluate();
    });
    connect(compareButton_, &QPushButton::clicked, this, [this] { compareSelected(); });
    connect(deleteButton_, &QPushButton::clicked, this, [this] { deleteRuns(list_->selectedFolders()); });
    connect(list_, &RunList::deleteRequested, this, [this] { deleteRuns(list_->selectedFolders()); });
    showRow->addWidget(deleteButton_);
    showRow->addStretch(1);
    showRow->addWidget(compareButton_);
    showRow->addWidget(evaluateButton_);
    showRow->addWidget(replayButton_);
    showRow->addWidget(controllerButton_);
    runsLayout->addLayout(showRow);

    result_->setReadOnly(true);
    evaluation_ = new EvaluationPanel;
    evaluation_->setSeedCount(settings::evaluationSeeds.get());
    details_ = new QTabWidget;
    details_->setDocumentMode(true);
    details_->addTab(result_, tr("Summary"));
    details_->addTab(evaluation_, tr("Evaluation"));
    connect(list_, &RunList::runActivated, this, [this](const QString& f) { openRun(f); });
    connect(list_, &QTreeWidget::currentItemChanged, this, [this] { currentChanged(); });
    connect(list_, &QTreeWidget::itemSelectionChanged, this, [this] { updateButtons(); });
    connect(list_, &RunList::runsChanged, this, [this] { updateFilters(); });
    connect(evaluation_, &EvaluationPanel::evaluationFinished, this, [this] { updateButtons(); });

    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(convergence_);
    right->addWidget(runsBox);
    right->addWidget(details_);
    right->setStretchFactor(0, 2);
    right->setStretchFactor(1, 3);
    right->setStretchFactor(2, 2);
    // The evaluation's numbers and strip plot need room: the list gives some up when its tab opens.
    connect(details_, &QTabWidget::currentChanged, this, [this, right](int tab) {
        const QList<int> sizes = right->sizes();
        const int total = sizes.value(0) + sizes.value(1) + sizes.value(2);
        if (details_->widget(tab) == evaluation_ && sizes.value(2) < total * 2 / 5) {
            right->setSizes({total / 5, total * 2 / 5, total - total / 5 - total * 2 / 5});
        }
    });
    convergence_->setMinimumHeight(160);
    details_->setMinimumHeight(120);
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(settingsBox);
    layout->addWidget(right, 1);
    cancelButton_->setEnabled(false);

    connect(queue_, &DesignQueue::started, this, &RunPanel::watch);
    connect(queue_, &DesignQueue::finished, this, &RunPanel::jobFinished);
    connect(queue_, &DesignQueue::changed, this, [this] {
        cancelButton_->setEnabled(queue_->running() != nullptr);
        refreshList();
    });

    // The settings last used, not the paper's budget, after a restart.
    if (const QString last = settings::lastDesignSettings.get(); !last.isEmpty()) {
        try {
            form_->setSettings(
                DesignSettings::fromJson(nlohmann::json::parse(last.toStdString()), "settings"));
        } catch (const std::exception&) { // an older program's, or damaged: the defaults
        }
    }
    if (const int threads = settings::lastDesignThreads.get(); threads > 0) {
        form_->setThreads(threads);
    }
    connect(form_, &DesignSettingsForm::changed, this, [this] { updateExpected(); });
    updateExpected();
    updateButtons();
}

RunPanel::~RunPanel() {
    remember();
    delete queue_; // stops and joins the running job while the widgets it reports to still exist
}

void RunPanel::remember() const {
    settings::lastDesignSettings.set(QString::fromStdString(form_->settings().json().dump()));
    settings::lastDesignThreads.set(form_->threads());
    settings::evaluationSeeds.set(evaluation_->seedCount());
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
    currentChanged();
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
    if (const auto e = DurationEstimate(measured()).of(s, form_->threads());
        e && e->seconds > kLongRunSeconds) {
        const QString text = tr("This design is %1 on %2 threads. Start it?")
                                 .arg(DurationEstimate(measured()).text(s, form_->threads()))
                                 .arg(form_->threads());
        if (askLong_ && !askLong_(text)) {
            showMessage(tr("Not started: %1").arg(DurationEstimate(measured()).text(s, form_->threads())),
                        false);
            return {};
        }
    }
    remember();
    const QString folder = queue_->freeFolder(runsRoot(), document_->mission().name, s.method, s.seed);
    auto job = std::make_unique<DesignJob>(folder, s, document_->mission(), form_->threads());
    showMessage(tr("Queued %1").arg(job->label()), false);
    queue_->add(std::move(job));
    list_->selectFolder(folder); // the run just started is the one to watch
    return folder;
}

bool RunPanel::resume(const QString& folder) {
    // A run outside the folder listed (an interrupted one, the runs folder changed since) says its state.
    const QString state =
        list_->folders().contains(folder)
            ? list_->state(folder)
            : QString::fromUtf8(core::stateKey(core::RunFolder(folder.toStdString()).state()).data());
    if (folder.isEmpty() || state != QLatin1String("stopped") || queue_->queuedFolders().contains(folder) ||
        queue_->runningFolders().contains(folder)) {
        showMessage(tr("Select a stopped run to resume."), true);
        return false;
    }
    queue_->add(std::make_unique<DesignJob>(folder, form_->threads()));
    return true;
}

void RunPanel::stopAll() {
    remember();
    settings::interruptedRuns.set(queue_->stopAll());
}

QStringList RunPanel::interruptedRuns() const {
    QStringList out;
    for (const QString& f : settings::interruptedRuns.get()) {
        const core::RunState s = core::RunFolder(f.toStdString()).state();
        if (s == core::RunState::Stopped && !queue_->queuedFolders().contains(f) &&
            !queue_->runningFolders().contains(f)) {
            out << f;
        }
    }
    return out;
}

int RunPanel::resumeInterrupted() {
    int queued = 0;
    for (const QString& f : interruptedRuns()) {
        queued += resume(f) ? 1 : 0;
    }
    forgetInterrupted();
    return queued;
}

void RunPanel::forgetInterrupted() {
    settings::interruptedRuns.set({});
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
    long long before = 0; // what the folder holds: a resume replays it before it goes on
    if (job->isResume()) {
        try {
            if (const auto t = core::RunFolder(job->folder().toStdString()).timing()) {
                before = t->experimentsRun;
            }
        } catch (const std::exception&) { // counted from zero
        }
    }
    pace_.begin(before, clock_());
    // The plot draws the new job when nothing else is current, or it is.
    if (list_->selectedFolder().isEmpty() || list_->selectedFolder() == job->folder()) {
        shown_ = job->folder();
        convergence_->reset(job->label());
        try {
            convergence_->setIterations(core::RunFolder(job->folder().toStdString()).iterations());
        } catch (const std::exception&) { // a new run: none yet
        }
    }
    progress_->setValue(0);
    progressLabel_->setText(tr("Starting %1…").arg(job->label()));
    connect(job, &DesignJob::progressed, this, [this, listed = false](const core::DesignProgress& p) mutable {
        if (!listed) { // its folder and settings exist now
            listed = true;
            refreshList();
        }
        pace_.report(p.used, p.budget, clock_());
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
                     pace_.secondsLeft() ? duration(*pace_.secondsLeft()) : tr("—")));
    });
    connect(job, &DesignJob::iterationDone, this,
            [this, folder = job->folder()](const core::IterationRecord& it) {
                // Live only while it is the run shown; read from its folder when it becomes current, an
                // iteration may be there before its signal.
                if (shown_ == folder && !convergence_->hasIteration(it.loop, it.iteration)) {
                    convergence_->addIteration(it);
                }
            });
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
    updateExpected();
    updateButtons();
}

void RunPanel::openRun(const QString& folder) {
    if (list_->selectedFolder() != folder && list_->folders().contains(folder)) {
        list_->selectFolder(folder);
        if (list_->selectedFolder() == folder) {
            return; // opened when it became current (currentChanged)
        }
    }
    shown_ = folder;
    if (folder.isEmpty()) {
        convergence_->reset(tr("Convergence"));
        result_->clear();
        evaluation_->setRun({});
        return;
    }
    const core::RunFolder run(folder.toStdString());
    // The iterations so far (a run being written, or a broken record, shows what can be read).
    std::vector<core::IterationRecord> its;
    try {
        its = run.iterations();
    } catch (const std::exception&) {
    }
    const bool running = queue_->running() != nullptr && queue_->running()->folder() == folder;
    convergence_->reset(running ? queue_->running()->label() : QDir(runsRoot()).relativeFilePath(folder));
    convergence_->setIterations(its);
    result_->setPlainText(runSummary(run));
    evaluation_->setThreads(form_->threads());
    evaluation_->setRun(folder);
}

void RunPanel::currentChanged() {
    openRun(list_->selectedFolder());
    updateButtons();
}

void RunPanel::updateButtons() {
    const QString f = list_->selectedFolder();
    const QString state = list_->state(f);
    const bool finished = state == QLatin1String("finished");
    resumeButton_->setEnabled(!f.isEmpty() && state == QLatin1String("stopped"));
    replayButton_->setEnabled(finished);
    controllerButton_->setEnabled(finished);
    evaluateButton_->setEnabled(finished && !evaluation_->isBusy());
    const QStringList selected = list_->selectedFolders();
    compareButton_->setEnabled(selected.size() == 2);
    deleteButton_->setEnabled(!selected.isEmpty());
}

void RunPanel::updateFilters() {
    // The choices follow the runs listed; what was chosen stays chosen while it is there.
    const auto fill = [](QComboBox* box, const QStringList& values) {
        const QString chosen = box->currentData().toString();
        const bool blocked = box->blockSignals(true);
        while (box->count() > 1) {
            box->removeItem(1);
        }
        for (const QString& v : values) {
            box->addItem(v, v);
        }
        box->setCurrentIndex(std::max(0, box->findData(chosen)));
        box->blockSignals(blocked);
    };
    fill(missionFilter_, list_->missions());
    fill(methodFilter_, list_->methods());
    applyFilter();
}

void RunPanel::applyFilter() {
    RunFilter f;
    f.mission = missionFilter_->currentData().toString();
    f.method = methodFilter_->currentData().toString();
    f.state = stateFilter_->currentData().toString();
    f.text = textFilter_->text();
    if (f != list_->filter()) {
        list_->setFilter(f);
        updateButtons();
    }
}

std::vector<DurationEstimate::Measured> RunPanel::measured() const {
    std::vector<DurationEstimate::Measured> out;
    for (const RunList::Finished& f : list_->finishedWithTiming()) {
        out.push_back({f.settings, f.timing, f.date});
    }
    return out;
}

void RunPanel::updateExpected() {
    expected_->setText(expectedDuration());
}

QString RunPanel::expectedDuration() const {
    return DurationEstimate(measured()).text(form_->settings(), form_->threads());
}

int RunPanel::deleteRuns(const QStringList& folders) {
    QStringList refused, go;
    for (const QString& f : folders) {
        const QString state = list_->state(f);
        if (queue_->runningFolders().contains(f) || queue_->queuedFolders().contains(f) ||
            state == QLatin1String("running") || state == QLatin1String("queued") ||
            state == QLatin1String("busy") || (evaluation_->isBusy() && evaluation_->run() == f)) {
            refused << QDir(runsRoot()).relativeFilePath(f);
        } else {
            go << f;
        }
    }
    QStringList permanent;
    int deleted = 0;
    for (const QString& f : go) {
        if (trash_ && trash_(f)) {
            ++deleted;
        } else {
            permanent << f;
        }
    }
    // Where there is no trash, for good: only when asked and answered yes.
    if (!permanent.isEmpty() && confirmDelete_ && confirmDelete_(permanent)) {
        for (const QString& f : permanent) {
            deleted += QDir(f).removeRecursively() ? 1 : 0;
        }
        permanent.clear();
    }
    QString text = deleted == 1 ? tr("Deleted 1 run.") : tr("Deleted %1 runs.").arg(deleted);
    if (!refused.isEmpty()) {
        text +=
            QLatin1Char(' ') +
            tr("Not deleted while running, queued or in use: %1.").arg(refused.join(QStringLiteral(", ")));
    }
    if (!permanent.isEmpty()) {
        text += QLatin1Char(' ') + tr("Kept (no trash here, and not confirmed): %1.").arg(permanent.size());
    }
    showMessage(text, !refused.isEmpty());
    refreshList();
    return deleted;
}

bool RunPanel::compareSelected() {
    const QStringList selected = list_->selectedFolders();
    if (selected.size() != 2) {
        showMessage(tr("Select exactly two runs to compare (Ctrl+click the second)."), true);
        return false;
    }
    emit compareRequested(selected[0], selected[1]);
    return true;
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
