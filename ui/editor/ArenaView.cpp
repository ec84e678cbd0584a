// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/ArenaView.h"

#include "ui/editor/ArenaScene.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QScrollBar>
#include <QWheelEvent>

#include <cmath>

namespace dtf::ui {

ArenaView::ArenaView(ArenaScene* scene, QWidget* parent) : QGraphicsView(scene, parent), arenaScene_(scene) {
    setRenderHint(QPainter::Antialiasing);
    setDragMode(QGraphicsView::RubberBandDrag);
    setRubberBandSelectionMode(Qt::IntersectsItemShape);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setViewportUpdateMode(QGraphicsView::SmartViewportUpdate);
    setBackgroundBrush(QColor(236, 236, 232));
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 280);
    // Panning moves the scroll bars; they stay hidden so that the fitted arena is not framed by them.
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
}

void ArenaView::zoomBy(double factor) {
    const double next = pixelsPerMetre() * factor;
    if (next < 50.0 || next > 20000.0) {
        return;
    }
    fitted_ = false;
    scale(factor, factor);
}

void ArenaView::fitToWindow() {
    fitted_ = true;
    fitInView(arenaScene_->arenaRect(), Qt::KeepAspectRatio);
}

double ArenaView::pixelsPerMetre() const {
    return 1000.0 * transform().m11();
}

void ArenaView::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    zoomBy(std::pow(1.15, steps));
    event->accept();
}

void ArenaView::resizeEvent(QResizeEvent* event) {
    QGraphicsView::resizeEvent(event);
    if (fitted_) {
        fitToWindow();
    }
}

void ArenaView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::MiddleButton || (spaceHeld_ && event->button() == Qt::LeftButton)) {
        panning_ = true;
        panFrom_ = event->position().toPoint();
        viewport()->setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    // The rubber band only where the selection tool is on: the region tools draw with the left button, and
    // the arena mode draws its own band over the wall blocks.
    setDragMode(arenaScene_->tool() == ArenaScene::Tool::Select &&
                        arenaScene_->mode() == ArenaScene::Mode::Demonstrations
                    ? RubberBandDrag
                    : NoDrag);
    QGraphicsView::mousePressEvent(event);
}

void ArenaView::mouseMoveEvent(QMouseEvent* event) {
    if (panning_) {
        const QPoint d = event->position().toPoint() - panFrom_;
        panFrom_ = event->position().toPoint();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        fitted_ = false;
        event->accept();
        return;
    }
    QGraphicsView::mouseMoveEvent(event);
}

void ArenaView::mouseReleaseEvent(QMouseEvent* event) {
    if (panning_) {
        panning_ = false;
        viewport()->unsetCursor();
        event->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
}

void ArenaView::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        spaceHeld_ = true;
        viewport()->setCursor(Qt::OpenHandCursor);
        return;
    }
    QGraphicsView::keyPressEvent(event);
}

void ArenaView::keyReleaseEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        spaceHeld_ = false;
        viewport()->unsetCursor();
        return;
    }
    QGraphicsView::keyReleaseEvent(event);
}

} // namespace dtf::ui
