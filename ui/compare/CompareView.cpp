// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/compare/CompareView.h"

#include "core/design/DesignMethod.h"
#include "core/design/RunFolder.h"
#include "ui/controller/ControllerView.h"
#include "ui/replay/ReplayView.h"
#include "ui/replay/TimelineSlider.h"

#include <QComboBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <optional>

namespace dtf::ui {

namespace {
constexpr double kTickSeconds = 0.04; // 25 frames per second on screen, as a single replay

/// What a run folder gives a side: read whole before anything is shown, so that a bad folder changes
/// nothing.
struct OpenedRun {
    core::Mission mission;
    core::ControllerDescription controller;
    QString label;
};

OpenedRun openRun(const QString& folder) {
    const core::RunFolder run(folder.toStdString());
    const core::DesignResult result = run.result();
    OpenedRun out{run.mission(), result.controller, {}};
    out.label = QStringLiteral("%1 (%2, %3) · L2 = %4")
                    .arg(QFileInfo(folder).fileName(), QString::fromStdString(out.mission.name),
                         QString::fromUtf8(core::methodLabel(result.method).data(),
                                           static_cast<qsizetype>(core::methodLabel(result.method).size())))
                    .arg(result.score.l2, 0, 'f', 3);
    return out;
}
} // namespace

CompareView::CompareView(QWidget* parent)
    : QWidget(parent), seed_(new QSpinBox), slider_(new TimelineSlider),
      playButton_(new QPushButton(tr("Play"))), speedBox_(new QComboBox), timeLabel_(new QLabel),
      message_(new QLabel) {
    auto* replays = new QWidget;
    auto* replayRow = new QHBoxLayout(replays);
    replayRow->setContentsMargins(0, 0, 0, 0);
    auto* diagrams = new QWidget;
    auto* diagramRow = new QHBoxLayout(diagrams);
    diagramRow->setContentsMargins(0, 0, 0, 0);
    for (std::size_t k = 0; k < sides_.size(); ++k) {
        Side& s = sides_[k];
        s.replay = new ReplayView;
        s.replay->setControlsShown(false);
        s.replay->setObjectName(k == 0 ? QStringLiteral("replayA") : QStringLiteral("replayB"));
        s.controller = new ControllerView;
        s.controller->setStringShown(false);
        s.controller->setObjectName(k == 0 ? QStringLiteral("controllerA") : QStringLiteral("controllerB"));
        replayRow->addWidget(s.replay, 1);
        diagramRow->addWidget(s.controller, 1);
    }
    // The replays first; the diagrams below, as tall as the user drags them.
    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->addWidget(replays);
    splitter->addWidget(diagrams);
    splitter->setObjectName(QStringLiteral("compareSplitter"));
    // Three fifths for the replays, two for the diagrams (the arenas would otherwise take all they ask for).
    splitter->setSizes({3000, 2000});

    seed_->setRange(0, 2'000'000'000);
    seed_->setValue(1);
    seed_->setPrefix(tr("seed "));
    seed_->setObjectName(QStringLiteral("compareSeed"));
    seed_->setToolTip(tr("Both runs are simulated on this seed"));
    seed_->setKeyboardTracking(false); // one simulation when the number is entered, not one per digit
    connect(seed_, &QSpinBox::valueChanged, this, [this](int v) {
        if (hasRuns_) {
            simulateBoth(static_cast<std::uint64_t>(v));
        }
    });
    playButton_->setObjectName(QStringLiteral("comparePlay"));
    connect(playButton_, &QPushButton::clicked, this, [this] { isPlaying() ? pause() : play(); });
    auto* back = new QPushButton(QStringLiteral("◀|"));
    auto* forward = new QPushButton(QStringLiteral("|▶"));
    back->setToolTip(tr("One step back"));
    forward->setToolTip(tr("One step forward"));
    back->setObjectName(QStringLiteral("compareBack"));
    forward->setObjectName(QStringLiteral("compareForward"));
    connect(back, &QPushButton::clicked, this, [this] { setTime(time_ - step_); });
    connect(forward, &QPushButton::clicked, this, [this] { setTime(time_ + step_); });
    for (double f : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0}) {
        speedBox_->addItem(QStringLiteral("%1×").arg(f), f);
    }
    speedBox_->setCurrentIndex(2);
    connect(speedBox_, &QComboBox::currentIndexChanged, this,
            [this] { setSpeed(speedBox_->currentData().toDouble()); });
    slider_->setObjectName(QStringLiteral("compareSlider"));
    connect(slider_, &QSlider::valueChanged, this, [this](int v) { setTime(v * step_); });
    timer_.setInterval(static_cast<int>(kTickSeconds * 1000));
    connect(&timer_, &QTimer::timeout, this, [this] { advance(); });

    auto* controls = new QHBoxLayout;
    controls->addWidget(playButton_);
    controls->addWidget(back);
    controls->addWidget(forward);
    controls->addWidget(timeLabel_, 1);
    controls->addWidget(speedBox_);
    controls->addWidget(seed_);
    message_->setObjectName(QStringLiteral("compareMessage"));
    message_->setWordWrap(true);
    message_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    message_->setFixedHeight(2 * message_->fontMetrics().lineSpacing() + 4);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(splitter, 1);
    layout->addWidget(slider_);
    layout->addLayout(controls);
    layout->addWidget(message_);
    showMessage(tr("Compare: choose two finished runs."));
    updateTimeLine();
}

CompareView::~CompareView() = default;

bool CompareView::setRuns(const QString& runFolderA, const QString& runFolderB) {
    std::array<std::optional<OpenedRun>, 2> opened;
    const std::array<QString, 2> folders{runFolderA, runFolderB};
    for (std::size_t k = 0; k < folders.size(); ++k) {
        try {
            opened[k] = openRun(folders[k]);
        } catch (const std::exception& e) {
            showMessage(tr("Cannot compare: run %1 (%2): %3")
                            .arg(k == 0 ? QStringLiteral("A") : QStringLiteral("B"), folders[k],
                                 QString::fromUtf8(e.what())));
            return false;
        }
    }
    pause();
    for (std::size_t k = 0; k < sides_.size(); ++k) {
        Side& s = sides_[k];
        s.label = opened[k]->label;
        s.replay->setRun(opened[k]->mission, opened[k]->controller, s.label);
        s.controller->setController(opened[k]->controller, s.label);
    }
    hasRuns_ = true;
    time_ = 0.0;
    simulateBoth(seed());
    return true;
}

void CompareView::simulateBoth(std::uint64_t seed) {
    pause();
    {
        const QSignalBlocker block(seed_);
        seed_->setValue(static_cast<int>(seed));
    }
    for (Side& s : sides_) {
        s.replay->simulate(seed);
    }
    updateTimeLine();
    setTime(time_);
    showMessage(tr("Both runs simulated on seed %1").arg(seed));
}

void CompareView::setSeed(std::uint64_t seed) {
    if (hasRuns_) {
        simulateBoth(seed);
    } else {
        const QSignalBlocker block(seed_);
        seed_->setValue(static_cast<int>(seed));
    }
}

std::uint64_t CompareView::seed() const {
    return static_cast<std::uint64_t>(seed_->value());
}

void CompareView::updateTimeLine() {
    duration_ = 0.0;
    step_ = 0.0;
    for (const Side& s : sides_) {
        const double dt = s.replay->frameCount() > 0 ? s.replay->recording().controlStep : 0.0;
        duration_ = std::max(duration_, s.replay->duration());
        if (dt > 0.0) {
            step_ = step_ > 0.0 ? std::min(step_, dt) : dt;
        }
    }
    if (step_ <= 0.0) {
        step_ = 0.1;
    }
    const QSignalBlocker block(slider_);
    slider_->setRange(0, static_cast<int>(std::lround(duration_ / step_)));
    slider_->setPageStep(std::max(1, static_cast<int>(std::lround(10.0 / step_)))); // 10 s
}

void CompareView::setTime(double seconds) {
    time_ = std::clamp(seconds, 0.0, duration_);
    for (Side& s : sides_) {
        s.replay->setTime(time_);
    }
    const int position = static_cast<int>(std::lround(time_ / step_));
    {
        const QSignalBlocker block(slider_);
        slider_->setValue(position);
    }
    timeLabel_->setText(hasRuns_ ? tr("t = %1 s").arg(time_, 0, 'f', 1) : tr("t = —"));
}

void CompareView::play() {
    if (duration_ > 0.0) {
        if (time_ >= duration_) {
            setTime(0.0);
        }
        timer_.start();
    }
    playButton_->setText(isPlaying() ? tr("Pause") : tr("Play"));
}

void CompareView::pause() {
    timer_.stop();
    playButton_->setText(tr("Play"));
}

void CompareView::setSpeed(double factor) {
    speed_ = std::clamp(factor, 0.25, 16.0);
    const int i = speedBox_->findData(speed_);
    if (i >= 0 && i != speedBox_->currentIndex()) {
        speedBox_->setCurrentIndex(i);
    }
}

void CompareView::advance() {
    // Real time at 1x, as a single replay plays.
    const double next = time_ + speed_ * kTickSeconds;
    if (next >= duration_) {
        setTime(duration_);
        pause();
        return;
    }
    setTime(next);
}

QString CompareView::message() const {
    return message_->text();
}

void CompareView::showMessage(const QString& text) {
    message_->setText(text);
    message_->setToolTip(text);
    emit statusMessage(text, 5000);
}

} // namespace dtf::ui
