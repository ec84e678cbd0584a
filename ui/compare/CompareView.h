// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QTimer>
#include <QWidget>

#include <array>
#include <cstdint>

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace dtf::ui {

class ControllerView;
class ReplayView;
class TimelineSlider;

/// Two designs side by side: each run re-simulated on the same seed and replayed in step (one clock, one
/// slider, one play button), each titled with its run and its L2, and their controllers' state diagrams
/// below. The runs may be of different missions: each replay shows its own mission, the seed and the time
/// are shared (a shorter mission rests on its last frame).
class CompareView : public QWidget {
    Q_OBJECT
public:
    explicit CompareView(QWidget* parent = nullptr);
    ~CompareView() override;

    /// Opens two finished run folders (core::RunFolder: the mission it ran and its result) and simulates
    /// both on the seed shown. False, with the folder and the reason shown, when either cannot be read:
    /// the runs shown until then stay.
    bool setRuns(const QString& runFolderA, const QString& runFolderB);

    /// 0 is run A (left), 1 is run B (right).
    ReplayView* replay(int side) const { return sides_.at(static_cast<std::size_t>(side)).replay; }
    ControllerView* controller(int side) const {
        return sides_.at(static_cast<std::size_t>(side)).controller;
    }
    /// "design-1 (EA, DTF-2SO) · L2 = 2.662"
    QString runLabel(int side) const { return sides_.at(static_cast<std::size_t>(side)).label; }

    /// Re-simulates both runs on this seed, at the same time as before.
    void setSeed(std::uint64_t seed);
    std::uint64_t seed() const;

    /// The shared time (seconds from the start); both replays show their frame at it.
    double time() const { return time_; }
    void setTime(double seconds);
    void play();
    void pause();
    bool isPlaying() const { return timer_.isActive(); }
    void setSpeed(double factor); ///< 0.25 ... 16
    QString message() const;

signals:
    void statusMessage(const QString& text, int timeoutMs = 0);

private:
    struct Side {
        QString label;
        ReplayView* replay = nullptr;
        ControllerView* controller = nullptr;
    };
    void advance();
    void simulateBoth(std::uint64_t seed);
    /// The shared time line: its length and step are the longer and finer of the two runs'.
    void updateTimeLine();
    void showMessage(const QString& text);

    std::array<Side, 2> sides_;
    bool hasRuns_ = false;
    double time_ = 0.0;
    double step_ = 0.1;     // seconds per slider position
    double duration_ = 0.0; // the longer run's
    double speed_ = 1.0;
    QTimer timer_;
    QSpinBox* seed_;
    TimelineSlider* slider_;
    QPushButton* playButton_;
    QComboBox* speedBox_;
    QLabel* timeLabel_;
    QLabel* message_;
};

} // namespace dtf::ui
