// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/WallTimeline.h"

#include "core/mission/WallPainting.h"
#include "ui/ColourPalette.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace dtf::ui {

namespace {
constexpr int kLeft = 44, kRight = 14, kTop = 16, kStrip = 36, kMarkers = 14, kAxis = 14;

double snapped(double seconds) {
    return std::round(seconds * 10.0) / 10.0; // whole control steps
}

int blockCount() {
    return static_cast<int>(sim::Arena::paperHexagonVertices().size()) * sim::Arena::kPaperBlocksPerWall;
}
} // namespace

WallTimeline::WallTimeline(QWidget* parent) : QWidget(parent) {
    setMouseTracking(false);
    setToolTip(tr("The wall colours of each block over the run. Click to see the arena at a time; drag a "
                  "change's marker (the cue) to move it."));
}

void WallTimeline::setMission(const core::Mission& mission) {
    mission_ = mission;
    time_ = std::clamp(time_, 0.0, mission_.duration);
    update();
}

void WallTimeline::setSelectedBlocks(const std::set<int>& blocks) {
    selected_ = blocks;
    update();
}

void WallTimeline::setTime(double seconds) {
    const double t = std::clamp(snapped(seconds), 0.0, mission_.duration);
    if (t != time_) {
        time_ = t;
        update();
        emit timeChanged(time_);
    }
}

QRectF WallTimeline::stripRect() const {
    return QRectF(kLeft, kTop, std::max(10, width() - kLeft - kRight), kStrip);
}

double WallTimeline::xOf(double seconds) const {
    const QRectF r = stripRect();
    return r.left() + r.width() * (mission_.duration > 0 ? seconds / mission_.duration : 0.0);
}

double WallTimeline::timeAt(double x) const {
    const QRectF r = stripRect();
    return std::clamp((x - r.left()) / r.width() * mission_.duration, 0.0, mission_.duration);
}

int WallTimeline::markerY() const {
    return kTop + kStrip + kMarkers / 2;
}

QSize WallTimeline::sizeHint() const {
    return {600, kTop + kStrip + kMarkers + kAxis + 4};
}

QSize WallTimeline::minimumSizeHint() const {
    return {240, kTop + kStrip + kMarkers + kAxis + 4};
}

void WallTimeline::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    const QRectF strip = stripRect();
    const int blocks = blockCount();
    const double row = strip.height() / blocks;
    const std::vector<double> changes = core::wallChangeTimes(mission_.walls);
    // The strip: between two changes every block keeps its colour.
    std::vector<double> cuts = {0.0};
    for (double t : changes) {
        if (t > 0.0 && t < mission_.duration) {
            cuts.push_back(t);
        }
    }
    cuts.push_back(mission_.duration);
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const std::vector<sim::Colour> colours = core::wallColoursAt(mission_.walls, cuts[k], blocks);
        const double x0 = xOf(cuts[k]), x1 = xOf(cuts[k + 1]);
        for (int b = 0; b < blocks; ++b) {
            p.fillRect(QRectF(x0, strip.top() + b * row, x1 - x0, row + 0.5),
                       ColourPalette::led(colours[static_cast<std::size_t>(b)]));
        }
    }
    p.setPen(QColor(60, 60, 60));
    p.drawRect(strip);
    QFont small = font();
    small.setPixelSize(10);
    p.setFont(small);
    p.drawText(QRectF(0, strip.top(), kLeft - 10, strip.height()), Qt::AlignRight | Qt::AlignVCenter,
               tr("blocks"));
    // The selected blocks' rows, marked at the left.
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0, 110, 230));
    for (int b : selected_) {
        p.drawRect(QRectF(kLeft - 7, strip.top() + b * row, 5, std::max(1.0, row)));
    }
    // The sub-missions' ends, labelled above the strip.
    for (const core::SubMission& s : mission_.subMissions) {
        const double x = xOf(s.end);
        p.setPen(QPen(QColor(30, 30, 30), 1.0, Qt::DashLine));
        p.drawLine(QPointF(x, kTop - 2), QPointF(x, strip.bottom()));
        p.setPen(QColor(30, 30, 30));
        const QString text = tr("%1 ends").arg(QString::fromStdString(s.label));
        const double w = p.fontMetrics().horizontalAdvance(text);
        p.drawText(QRectF(std::clamp(x - w - 3, 0.0, width() - w), 0, w + 2, kTop - 2), Qt::AlignBottom,
                   text);
    }
    // The changes' markers: triangles under the strip; the one at 0 s (the first colours) does not move.
    for (double t : changes) {
        const double x = xOf(t);
        QPainterPath tri;
        const double y = strip.bottom() + 2;
        tri.moveTo(x, y);
        tri.lineTo(x - 5, y + kMarkers - 4);
        tri.lineTo(x + 5, y + kMarkers - 4);
        tri.closeSubpath();
        p.setPen(QPen(QColor(30, 30, 30), 1.0));
        p.setBrush(t > 0.0 ? QColor(250, 200, 40) : QColor(180, 180, 180));
        p.drawPath(tri);
    }
    // The axis: a label every 10, 20 or 30 s, as room allows.
    p.setPen(QColor(60, 60, 60));
    const double every = mission_.duration <= 60 ? 10.0 : mission_.duration <= 180 ? 20.0 : 60.0;
    for (double t = 0.0; t <= mission_.duration + 1e-9; t += every) {
        const double x = xOf(t);
        p.drawLine(QPointF(x, strip.bottom() + kMarkers), QPointF(x, strip.bottom() + kMarkers + 3));
        p.drawText(QRectF(x - 20, strip.bottom() + kMarkers + 2, 40, kAxis), Qt::AlignHCenter | Qt::AlignTop,
                   QString::number(t, 'f', 0));
    }
    // The time shown.
    const double x = xOf(time_);
    p.setPen(QPen(QColor(200, 30, 30), 2.0));
    p.drawLine(QPointF(x, kTop - 4), QPointF(x, strip.bottom() + 2));
    p.drawText(QRectF(std::min(x + 3, width() - 60.0), strip.bottom() + kMarkers + 2, 60, kAxis),
               Qt::AlignLeft | Qt::AlignTop, tr("%1 s").arg(time_, 0, 'f', 1));
}

void WallTimeline::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) {
        return;
    }
    const QPointF at = event->position();
    draggedChange_.reset();
    if (std::abs(at.y() - markerY()) <= kMarkers) {
        double best = 7.0;
        for (double t : core::wallChangeTimes(mission_.walls)) {
            if (t > 0.0 && std::abs(xOf(t) - at.x()) < best) {
                best = std::abs(xOf(t) - at.x());
                draggedChange_ = t;
            }
        }
    }
    if (draggedChange_) {
        ++gesture_;
        return;
    }
    draggingTime_ = true;
    setTime(timeAt(at.x()));
}

void WallTimeline::mouseMoveEvent(QMouseEvent* event) {
    if (draggedChange_) {
        emit changeDragged(*draggedChange_, snapped(timeAt(event->position().x())), gesture_);
    } else if (draggingTime_) {
        setTime(timeAt(event->position().x()));
    }
}

void WallTimeline::mouseReleaseEvent(QMouseEvent*) {
    draggedChange_.reset();
    draggingTime_ = false;
}

} // namespace dtf::ui
