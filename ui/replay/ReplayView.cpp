// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/replay/ReplayView.h"

#include "core/evaluation/RecordedRun.h"
#include "sim/control/SwitchedController.h"
#include "ui/arena/ArenaItem.h"
#include "ui/arena/RobotItem.h"
#include "ui/arena/StartItem.h"
#include "ui/document/FileDialogs.h"
#include "ui/replay/ReplayRobotItem.h"
#include "ui/replay/TimelineSlider.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFontMetricsF>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QHBoxLayout>
#include <QImage>
#include <QImageWriter>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QSaveFile>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace dtf::ui {

namespace {
/// A view that keeps the whole arena in sight.
class FittedView : public QGraphicsView {
public:
    using QGraphicsView::QGraphicsView;
    QRectF fitRect;

protected:
    void resizeEvent(QResizeEvent* e) override {
        QGraphicsView::resizeEvent(e);
        fitInView(fitRect, Qt::KeepAspectRatio);
    }
};
constexpr double kTickSeconds = 0.04; // 25 frames per second on screen

/// The exported frames' caption, in pixels: 16 px on a frame 800 px high, smaller on smaller frames.
QFont captionFont(QSize size) {
    QFont f;
    f.setPixelSize(std::clamp(size.height() / 50, 10, 28));
    return f;
}
} // namespace

ReplayView::ReplayView(QWidget* parent)
    : QWidget(parent), arena_(sim::Arena::paperHexagon()), scene_(new QGraphicsScene(this)),
      view_(new FittedView(scene_)), slider_(new TimelineSlider), runTools_(new QWidget),
      playBar_(new QWidget), time_(new QLabel), title_(new QLabel), message_(new QLabel), seed_(new QSpinBox),
      speedBox_(new QComboBox), trailsBox_(new QCheckBox(tr("Trails"))),
      demosBox_(new QCheckBox(tr("Demonstrations at the sub-missions' ends"))) {
    view_->setRenderHint(QPainter::Antialiasing);
    view_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    view_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    view_->setBackgroundBrush(QColor(236, 236, 232));
    seed_->setRange(0, 2'000'000'000);
    seed_->setValue(1);
    seed_->setPrefix(tr("seed "));
    for (double s : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0}) {
        speedBox_->addItem(QStringLiteral("%1×").arg(s), s);
    }
    speedBox_->setCurrentIndex(2);
    demosBox_->setChecked(true);
    auto* simulateButton = new QPushButton(tr("Simulate"));
    auto* openButton = new QPushButton(tr("Open recording…"));
    auto* playButton = new QPushButton(tr("Play"));
    playButton->setObjectName(QStringLiteral("playButton"));
    playButton_ = playButton;
    auto* back = new QPushButton(QStringLiteral("◀|"));
    auto* forward = new QPushButton(QStringLiteral("|▶"));
    back->setToolTip(tr("One step back"));
    forward->setToolTip(tr("One step forward"));
    auto* exportButton = new QPushButton(tr("Export frames…"));
    connect(simulateButton, &QPushButton::clicked, this,
            [this] { simulate(static_cast<std::uint64_t>(seed_->value())); });
    connect(openButton, &QPushButton::clicked, this, [this] {
        const QString p = FileDialogs::openFile(this, tr("Open recording"), QString(),
                                                tr("Recordings (*.dtfrec *.rec);;All files (*)"));
        if (!p.isEmpty()) {
            openRecording(p);
        }
    });
    connect(playButton, &QPushButton::clicked, this, [this] { isPlaying() ? pause() : play(); });
    connect(back, &QPushButton::clicked, this, [this] { setFrame(frame_ - 1); });
    connect(forward, &QPushButton::clicked, this, [this] { setFrame(frame_ + 1); });
    connect(exportButton, &QPushButton::clicked, this, [this] {
        const QString d = FileDialogs::folder(this, tr("Export the frames into"), QString());
        if (!d.isEmpty()) {
            exportFrames(d, 5);
        }
    });
    connect(slider_, &QSlider::valueChanged, this, [this](int v) {
        if (v != frame_) {
            setFrame(v);
        }
    });
    connect(speedBox_, &QComboBox::currentIndexChanged, this,
            [this] { setSpeed(speedBox_->currentData().toDouble()); });
    connect(trailsBox_, &QCheckBox::toggled, this, [this](bool on) { setTrails(on); });
    connect(demosBox_, &QCheckBox::toggled, this, [this] { setFrame(frame_); });
    timer_.setInterval(static_cast<int>(kTickSeconds * 1000));
    connect(&timer_, &QTimer::timeout, this, [this] { advance(); });

    auto* tools = new QHBoxLayout(runTools_);
    tools->setContentsMargins(0, 0, 0, 0);
    tools->addWidget(seed_);
    tools->addWidget(simulateButton);
    tools->addWidget(openButton);
    tools->addWidget(exportButton);
    auto* top = new QHBoxLayout;
    top->addWidget(title_, 1);
    top->addWidget(runTools_);
    auto* controls = new QHBoxLayout(playBar_);
    controls->setContentsMargins(0, 0, 0, 0);
    controls->addWidget(playButton);
    controls->addWidget(back);
    controls->addWidget(forward);
    controls->addWidget(time_, 1);
    controls->addWidget(speedBox_);
    controls->addWidget(trailsBox_);
    controls->addWidget(demosBox_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(view_, 1);
    layout->addWidget(slider_);
    layout->addWidget(playBar_);
    // A fixed room of two lines, so that a long message does not shrink the arena (the layout jumping).
    message_->setWordWrap(true);
    message_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    message_->setFixedHeight(2 * message_->fontMetrics().lineSpacing() + 4);
    message_->setObjectName(QStringLiteral("replayMessage"));
    layout->addWidget(message_);
    title_->setText(tr("Replay: choose a finished run in the Runs tab, or open a recording."));
    rebuildScene();
}

ReplayView::~ReplayView() = default;

void ReplayView::setRun(core::Mission mission, core::ControllerDescription controller, const QString& label) {
    pause();
    mission_ = std::move(mission);
    controller_ = std::move(controller);
    arena_ = mission_->arena();
    recording_ = {};
    switchedNames_ = controller_->switched();
    title_->setText(tr("Replay: %1").arg(label));
    rebuildScene();
}

void ReplayView::simulate(std::uint64_t seed) {
    if (!mission_ || !controller_) {
        showMessage(tr("Nothing to simulate: choose a finished run first."));
        return;
    }
    pause();
    seed_->setValue(static_cast<int>(seed));
    recording_ = core::recordRun(*mission_, *controller_, seed);
    switchedNames_ = controller_->switched();
    rebuildScene();
    showMessage(tr("Simulated %1 s on seed %2").arg(mission_->duration).arg(seed));
}

bool ReplayView::openRecording(const QString& path) {
    sim::Recording r;
    try {
        r = sim::Recording::load(path.toStdString());
    } catch (const std::exception& e) {
        showMessage(QString::fromUtf8(e.what()));
        return false;
    }
    if (!(r.controlStep > 0.0 && r.controlStep < 10.0)) {
        showMessage(tr("%1: the control step %2 s is not a step").arg(path).arg(r.controlStep));
        return false;
    }
    if (r.blockCount != static_cast<int>(arena_.blocks().size())) {
        showMessage(tr("%1: %2 wall blocks, but the arena has %3")
                        .arg(path)
                        .arg(r.blockCount)
                        .arg(arena_.blocks().size()));
        return false;
    }
    pause();
    recording_ = std::move(r);
    // A recording does not say which controller made it; the second machine's states do.
    switchedNames_ = std::any_of(recording_.frames.begin(), recording_.frames.end(), [](const auto& f) {
        return std::any_of(f.robots.begin(), f.robots.end(), [](const auto& robot) {
            return robot.state >= sim::SwitchedController::kSecondStateOffset;
        });
    });
    rebuildScene();
    showMessage(
        tr("Opened %1: %2 frames of %3 robots").arg(path).arg(frameCount()).arg(recording_.robotCount));
    return true;
}

void ReplayView::rebuildScene() {
    scene_->clear();
    robots_.clear();
    trails_items_.clear();
    demos_.clear();
    arenaItem_ = new ArenaItem(arena_);
    scene_->addItem(arenaItem_);
    // Where the robots start (a lead-in's runs start where it leaves them: nothing to draw).
    startItem_ = new StartItem(mission_ && !mission_->leadIn ? mission_->start : sim::StartDistribution());
    startItem_->setVisible(false);
    scene_->addItem(startItem_);
    static_cast<FittedView*>(view_)->fitRect = arenaItem_->boundingRect();
    view_->fitInView(arenaItem_->boundingRect(), Qt::KeepAspectRatio);
    for (int i = 0; i < recording_.robotCount; ++i) {
        auto* trail = scene_->addPath(QPainterPath(), QPen(QColor(60, 90, 160, 130), 4.0));
        trail->setZValue(5.0);
        trail->setVisible(trails_);
        trails_items_.push_back(trail);
        auto* item = new ReplayRobotItem(i);
        item->setSwitched(switchedNames_);
        scene_->addItem(item);
        robots_.push_back(item);
    }
    if (mission_) {
        for (const core::SubMission& s : mission_->subMissions) {
            std::vector<RobotItem*> items;
            for (const core::Demonstration& d : s.demonstrations) {
                for (std::size_t i = 0; i < d.robots.size(); ++i) {
                    auto* g = new RobotItem(static_cast<int>(i), true);
                    g->setPos(toScene(d.robots[i]));
                    g->setVisible(false);
                    scene_->addItem(g);
                    items.push_back(g);
                }
            }
            demos_.push_back(std::move(items));
        }
    }
    slider_->setRange(0, std::max(0, frameCount() - 1));
    frame_ = -1;
    setFrame(0);
}

int ReplayView::frameAtStep(int step) const {
    for (int i = 0; i < frameCount(); ++i) {
        if (recording_.frames[static_cast<std::size_t>(i)].step >= step) {
            return i;
        }
    }
    return frameCount() - 1;
}

void ReplayView::setFrame(int frame) {
    if (frameCount() == 0) {
        time_->setText(tr("t = —"));
        return;
    }
    frame = std::clamp(frame, 0, frameCount() - 1);
    frame_ = frame;
    position_ = frame;
    const sim::Recording::Frame& f = recording_.frames[static_cast<std::size_t>(frame)];
    for (std::size_t i = 0; i < robots_.size() && i < f.robots.size(); ++i) {
        const auto& r = f.robots[i];
        robots_[i]->setPos(toScene({r.x, r.y}));
        robots_[i]->setFrame(r.heading, r.led, r.state);
    }
    arenaItem_->setColours(f.blocks);
    if (trails_) {
        // The last 10 s of each robot's way.
        const int from = std::max(0, frame - 100);
        for (std::size_t i = 0; i < trails_items_.size(); ++i) {
            QPainterPath path;
            for (int k = from; k <= frame; ++k) {
                const auto& r = recording_.frames[static_cast<std::size_t>(k)].robots[i];
                const QPointF p = toScene({r.x, r.y});
                k == from ? path.moveTo(p) : path.lineTo(p);
            }
            trails_items_[i]->setPath(path);
        }
    }
    // The demonstrations of a sub-mission around its end (within 1 s), as the features compare them.
    const double t = f.step * recording_.controlStep;
    int shown = -1;
    if (mission_) {
        for (std::size_t k = 0; k < mission_->subMissions.size(); ++k) {
            if (demosBox_->isChecked() && std::abs(t - mission_->subMissions[k].end) <= 1.0 + 1e-9) {
                shown = static_cast<int>(k);
            }
        }
    }
    for (std::size_t k = 0; k < demos_.size(); ++k) {
        for (RobotItem* g : demos_[k]) {
            g->setVisible(static_cast<int>(k) == shown);
        }
    }
    startItem_->setVisible(t <= 1.0 + 1e-9);
    QString sub;
    if (mission_) {
        for (const core::SubMission& s : mission_->subMissions) {
            if (t <= s.end + 1e-9) {
                sub = tr(" · sub-mission %1").arg(QString::fromStdString(s.label));
                break;
            }
        }
    }
    time_->setText(tr("t = %1 s (step %2)%3%4")
                       .arg(t, 0, 'f', 1)
                       .arg(f.step)
                       .arg(sub, shown >= 0 ? tr(" · demonstrations shown") : QString()));
    const QSignalBlocker block(slider_);
    slider_->setValue(frame);
}

double ReplayView::frameTime() const {
    if (frameCount() == 0) {
        return 0.0;
    }
    return recording_.frames[static_cast<std::size_t>(frame_)].step * recording_.controlStep;
}

double ReplayView::duration() const {
    return frameCount() == 0 ? 0.0 : recording_.frames.back().step * recording_.controlStep;
}

void ReplayView::setTime(double seconds) {
    if (frameCount() == 0) {
        return;
    }
    // The step under way at that time; plus a hair, so that a time a clock has summed up (0.1 + 0.1 + ...)
    // lands on its step, not the one before.
    setFrame(frameAtStep(static_cast<int>(std::floor(seconds / recording_.controlStep + 1e-6))));
}

QStringList ReplayView::shownStateNames() const {
    QStringList out;
    for (const ReplayRobotItem* r : robots_) {
        out << r->stateName();
    }
    return out;
}

QString ReplayView::title() const {
    return title_->text();
}

void ReplayView::setControlsShown(bool shown) {
    runTools_->setVisible(shown);
    slider_->setVisible(shown);
    playBar_->setVisible(shown);
    message_->setVisible(shown);
}

std::vector<sim::Vec2> ReplayView::shownPositions() const {
    std::vector<sim::Vec2> out;
    for (const ReplayRobotItem* r : robots_) {
        out.push_back(fromScene(r->pos()));
    }
    return out;
}

bool ReplayView::startShown() const {
    return startItem_ != nullptr && startItem_->isVisible() &&
           (startItem_->start().isFixed() || startItem_->start().region().has_value());
}

bool ReplayView::demonstrationsShown() const {
    for (const auto& items : demos_) {
        if (!items.empty() && items.front()->isVisible()) {
            return true;
        }
    }
    return false;
}

void ReplayView::play() {
    if (frameCount() > 1) {
        if (frame_ >= frameCount() - 1) {
            setFrame(0);
        }
        timer_.start();
    }
    playButton_->setText(isPlaying() ? tr("Pause") : tr("Play"));
}

void ReplayView::pause() {
    timer_.stop();
    playButton_->setText(tr("Play")); // also when the replay stops by itself at its end
}

void ReplayView::setSpeed(double factor) {
    speed_ = std::clamp(factor, 0.25, 16.0);
    const int i = speedBox_->findData(speed_);
    if (i >= 0 && i != speedBox_->currentIndex()) {
        speedBox_->setCurrentIndex(i);
    }
}

void ReplayView::setTrails(bool on) {
    trails_ = on;
    for (QGraphicsPathItem* t : trails_items_) {
        t->setVisible(on);
    }
    if (trailsBox_->isChecked() != on) {
        trailsBox_->setChecked(on);
    }
    setFrame(frame_);
}

void ReplayView::advance() {
    // Real time at 1x: one 100-ms control step per 100 ms on screen.
    position_ += speed_ * kTickSeconds / recording_.controlStep;
    const int next = static_cast<int>(position_);
    if (next >= frameCount() - 1) {
        setFrame(frameCount() - 1);
        pause();
        return;
    }
    const double keep = position_;
    setFrame(next);
    position_ = keep;
}

QStringList ReplayView::exportFrames(const QString& folder, int stride, QSize size) {
    QStringList files;
    if (frameCount() == 0 || !QDir().mkpath(folder)) {
        showMessage(tr("Nothing to export, or the folder %1 cannot be made").arg(folder));
        return files;
    }
    const int keep = frame_;
    for (int i = 0; i < frameCount(); i += std::max(1, stride)) {
        setFrame(i);
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        image.fill(QColor(236, 236, 232));
        {
            const FrameLayout at = frameLayout(size);
            QPainter painter(&image);
            painter.setRenderHint(QPainter::Antialiasing);
            scene_->render(&painter, at.arena, arenaItem_->boundingRect(), Qt::KeepAspectRatio);
            painter.setPen(Qt::black);
            painter.setFont(captionFont(size));
            painter.drawText(at.caption, Qt::AlignLeft | Qt::AlignVCenter, time_->text());
        }
        // Numbered without gaps, as video tools read a sequence (frame-%05d.png).
        const QString path =
            QDir(folder).filePath(QStringLiteral("frame-%1.png").arg(files.size(), 5, 10, QChar('0')));
        QSaveFile f(path);
        if (!f.open(QIODevice::WriteOnly) || !image.save(&f, "PNG") || !f.commit()) {
            showMessage(tr("Cannot write %1").arg(path));
            break;
        }
        files << path;
    }
    setFrame(keep);
    showMessage(tr("Wrote %1 frames to %2").arg(files.size()).arg(folder));
    return files;
}

ReplayView::FrameLayout ReplayView::frameLayout(QSize size) {
    // The caption's band above the arena: the caption never covers the top wall, however the arena fits.
    const double band = std::ceil(QFontMetricsF(captionFont(size)).height() * 1.6);
    return {QRectF(0, band, size.width(), std::max(1.0, size.height() - band)),
            QRectF(10, 0, std::max(1, size.width() - 20), band)};
}

QString ReplayView::message() const {
    return message_->text();
}

void ReplayView::showMessage(const QString& text) {
    message_->setText(text);
    message_->setToolTip(text); // whole, should it not fit its two lines
    emit statusMessage(text, 5000);
}

} // namespace dtf::ui
