// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/Mission.h"

#include <QWidget>

#include <optional>
#include <set>

namespace dtf::ui {

/// The wall schedule as a small timeline of the run, from 0 to the mission's duration: a strip per block in
/// its colour over time (the selected blocks marked), the sub-missions' ends, a marker at each change of
/// colour, and the time shown. Click or drag on the strip to set the time (the arena is drawn as it is
/// then); drag a change's marker (the cue) to move it: changeDragged says where to, and the document, not the
/// widget, changes. Times are whole control steps (0.1 s).
class WallTimeline : public QWidget {
    Q_OBJECT
public:
    explicit WallTimeline(QWidget* parent = nullptr);

    /// What to show; the widget keeps a copy.
    void setMission(const core::Mission& mission);
    void setSelectedBlocks(const std::set<int>& blocks);
    double time() const { return time_; }
    void setTime(double seconds);

    /// Where the strip draws time t, and which time is at x (clamped to the run), in widget pixels.
    double xOf(double seconds) const;
    double timeAt(double x) const;
    /// The y of the change markers, for tests that drag them.
    int markerY() const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    void timeChanged(double seconds);
    /// The change that was at `from` seconds when the drag began is dragged to `to`; `gesture` is the
    /// drag's own id, so that its steps merge into one undo step.
    void changeDragged(double from, double to, int gesture);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    QRectF stripRect() const;

    core::Mission mission_;
    std::set<int> selected_;
    double time_ = 0.0;
    std::optional<double> draggedChange_; // the change's time when its drag began
    bool draggingTime_ = false;
    int gesture_ = 0;
};

} // namespace dtf::ui
