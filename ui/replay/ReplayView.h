// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"
#include "core/mission/Mission.h"
#include "sim/Recording.h"

#include <QTimer>
#include <QWidget>

#include <optional>

class QCheckBox;
class QComboBox;
class QGraphicsPathItem;
class QGraphicsScene;
class QGraphicsView;
class QLabel;
class QPushButton;
class QSpinBox;

namespace dtf::ui {

class ArenaItem;
class ReplayRobotItem;
class RobotItem;
class StartItem;
class TimelineSlider;

/// Plays what a designed swarm does: a controller re-simulated in its mission on a chosen seed
/// (core::recordRun, the run `dtf simulate` makes), or a recording file. Play, pause, step, scrub along the
/// time line, 0.25x to 16x; the robots' LED colours and PFSM states, the walls' colours as they change,
/// trails on demand, the sub-mission's demonstrations faintly around the end of each sub-mission, and the
/// mission's start region or poses faintly in the first second. Exports the replay as a numbered PNG
/// sequence, the time above the arena.
///
/// Its own controls can be hidden (setControlsShown) and the frame driven from outside (setTime), so that
/// several replays run on one clock (CompareView).
class ReplayView : public QWidget {
    Q_OBJECT
public:
    explicit ReplayView(QWidget* parent = nullptr);
    ~ReplayView() override;

    /// What to replay: a mission and its controller (a run folder's mission.json and controller.json).
    void setRun(core::Mission mission, core::ControllerDescription controller, const QString& label);
    /// Re-simulates on `seed` and shows the start.
    void simulate(std::uint64_t seed);
    /// Plays a recording file in the mission set by setRun (the paper's arena when none); false, with the
    /// reason shown, when it cannot be read or does not fit the arena.
    bool openRecording(const QString& path);

    const sim::Recording& recording() const { return recording_; }
    int frameCount() const { return static_cast<int>(recording_.frames.size()); }
    int frame() const { return frame_; }
    void setFrame(int frame);
    /// The frame at this many control steps (the first at or after it).
    int frameAtStep(int step) const;
    /// The time of the frame shown (seconds from the start), and of the last frame.
    double frameTime() const;
    double duration() const;
    /// Shows the frame of the step under way at this time (the last frame after the end).
    void setTime(double seconds);
    /// Robot positions drawn now (metres).
    std::vector<sim::Vec2> shownPositions() const;
    /// The robots' states as drawn now, by their names (core::recordedStateName).
    QStringList shownStateNames() const;
    /// The title above the arena ("Replay: <label>").
    QString title() const;
    /// Shows or hides the seed, the buttons, the slider, the play controls and the message line (the title
    /// and the arena stay): for a replay driven from outside, which shows the messages itself.
    void setControlsShown(bool shown);
    bool demonstrationsShown() const;
    /// Whether the start (region or fixed poses) is drawn now: in the first second of a mission that has one.
    bool startShown() const;

    void play();
    void pause();
    bool isPlaying() const { return timer_.isActive(); }
    void setSpeed(double factor); ///< 0.25 ... 16
    double speed() const { return speed_; }
    void setTrails(bool on);

    /// Writes every `stride`-th frame as folder/frame-00000.png ... at the given size; returns the files.
    QStringList exportFrames(const QString& folder, int stride = 1, QSize size = {900, 800});
    QString message() const;
    /// Where exportFrames draws at `size`: the arena, and the caption in a band of its own above it.
    struct FrameLayout {
        QRectF arena;
        QRectF caption;
    };
    static FrameLayout frameLayout(QSize size);

signals:
    void statusMessage(const QString& text, int timeoutMs = 0);

private:
    void rebuildScene();
    void advance();
    void showMessage(const QString& text);

    std::optional<core::Mission> mission_;
    std::optional<core::ControllerDescription> controller_;
    sim::Arena arena_;
    sim::Recording recording_;
    int frame_ = 0;
    double position_ = 0.0; // fractional frame while playing
    double speed_ = 1.0;
    bool trails_ = false;
    bool switchedNames_ = false; // name states as a switched controller's (A:s1, B:s1)
    QTimer timer_;
    QPushButton* playButton_ = nullptr;

    QGraphicsScene* scene_;
    QGraphicsView* view_;
    ArenaItem* arenaItem_ = nullptr;
    StartItem* startItem_ = nullptr;
    std::vector<ReplayRobotItem*> robots_;
    std::vector<QGraphicsPathItem*> trails_items_;
    std::vector<std::vector<RobotItem*>> demos_; // per sub-mission
    TimelineSlider* slider_;
    QWidget* runTools_;
    QWidget* playBar_;
    QLabel* time_;
    QLabel* title_;
    QLabel* message_;
    QSpinBox* seed_;
    QComboBox* speedBox_;
    QCheckBox* trailsBox_;
    QCheckBox* demosBox_;
};

} // namespace dtf::ui
