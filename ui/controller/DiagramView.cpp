// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/controller/DiagramView.h"

#include <QKeyEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace dtf::ui {

namespace {
constexpr double kStep = 1.25;      // one Ctrl++ or Ctrl+-
constexpr double kWheelStep = 1.15; // one notch of the wheel
constexpr double kMinScale = 0.05, kMaxScale = 12.0;
constexpr int kFitMargin = 6; // pixels kept free around a fitted drawing
} // namespace

DiagramView::DiagramView(QGraphicsScene* scene, QWidget* parent) : QGraphicsView(scene, parent) {
    setObjectName(QStringLiteral("diagramView"));
    setRenderHint(QPainter::Antialiasing);
    setBackgroundBrush(Qt::white);
    setDragMode(QGraphicsView::ScrollHandDrag);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setFocusPolicy(Qt::StrongFocus);
    // Dragging pans; bars would only frame the fitted drawing and take its room.
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
}

void DiagramView::zoomBy(double factor) {
    const double next = zoom() * factor;
    if (next < kMinScale || next > kMaxScale) {
        return;
    }
    fitted_ = false;
    QGraphicsView::scale(factor, factor);
}

double DiagramView::fitScaleFor(QSizeF drawing) const {
    const QSizeF room = QSizeF(viewport()->size()) - QSizeF(2 * kFitMargin, 2 * kFitMargin);
    if (drawing.isEmpty() || room.isEmpty()) {
        return 1.0;
    }
    return std::min({room.width() / drawing.width(), room.height() / drawing.height(), kMaxFitScale});
}

void DiagramView::fitToView() {
    fitted_ = true;
    const QRectF r = sceneRect();
    const double s = fitScaleFor(r.size());
    setTransform(QTransform::fromScale(s, s));
    centerOn(r.center());
}

std::optional<int> DiagramView::zoomKey(const QKeyEvent& event) {
    if (event.matches(QKeySequence::ZoomIn) ||
        (event.modifiers() & Qt::ControlModifier &&
         (event.key() == Qt::Key_Plus || event.key() == Qt::Key_Equal))) {
        return 1;
    }
    if (event.matches(QKeySequence::ZoomOut) ||
        (event.modifiers() & Qt::ControlModifier && event.key() == Qt::Key_Minus)) {
        return -1;
    }
    if (event.modifiers() & Qt::ControlModifier && event.key() == Qt::Key_0) {
        return 0;
    }
    return std::nullopt;
}

bool DiagramView::event(QEvent* event) {
    // The window's own zoom shortcuts (the editor's arena) must not take these keys while a diagram has
    // the focus.
    if (event->type() == QEvent::ShortcutOverride && zoomKey(*static_cast<QKeyEvent*>(event))) {
        event->accept();
        return true;
    }
    return QGraphicsView::event(event);
}

void DiagramView::keyPressEvent(QKeyEvent* event) {
    if (const std::optional<int> k = zoomKey(*event)) {
        // Keys zoom about the middle of the view, not wherever the mouse happens to be.
        setTransformationAnchor(QGraphicsView::AnchorViewCenter);
        if (*k == 0) {
            fitToView();
        } else {
            zoomBy(*k > 0 ? kStep : 1.0 / kStep);
        }
        setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
        event->accept();
        return;
    }
    QGraphicsView::keyPressEvent(event);
}

void DiagramView::wheelEvent(QWheelEvent* event) {
    const double notches = event->angleDelta().y() / 120.0;
    if (notches != 0.0) {
        zoomBy(std::pow(kWheelStep, notches));
    }
    event->accept();
}

void DiagramView::resizeEvent(QResizeEvent* event) {
    QGraphicsView::resizeEvent(event);
    emit viewportResized(viewport()->size());
    if (fitted_) {
        fitToView();
    }
}

} // namespace dtf::ui
