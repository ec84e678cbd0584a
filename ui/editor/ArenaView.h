// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QGraphicsView>

namespace dtf::ui {

class ArenaScene;

/// A view on an ArenaScene: rubber-band selection with the left button, pan with the middle button (or
/// Space held down), zoom with the wheel around the mouse, and "fit" to show the whole arena. It keeps
/// fitting the arena when resized until the user zooms.
class ArenaView : public QGraphicsView {
    Q_OBJECT
public:
    explicit ArenaView(ArenaScene* scene, QWidget* parent = nullptr);

    void zoomBy(double factor);
    void fitToWindow();
    /// Pixels per metre now shown.
    double pixelsPerMetre() const;

protected:
    void wheelEvent(QWheelEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;

private:
    ArenaScene* arenaScene_;
    bool fitted_ = true;
    bool panning_ = false;
    bool spaceHeld_ = false;
    QPoint panFrom_;
};

} // namespace dtf::ui
