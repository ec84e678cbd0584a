// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QGraphicsView>

#include <optional>

namespace dtf::ui {

/// A view on state diagrams: the whole scene fitted on open and on resize until the user zooms; zoom with
/// the wheel (with or without Ctrl) around the mouse, Ctrl++ and Ctrl+-, Ctrl+0 to fit again; pan by
/// dragging. Zooming is the view's transform only: the diagrams are not laid out again.
class DiagramView : public QGraphicsView {
    Q_OBJECT
public:
    explicit DiagramView(QGraphicsScene* scene, QWidget* parent = nullptr);

    void zoomBy(double factor);
    /// Shows the whole scene rectangle as large as it fits (not beyond kMaxFitScale), and keeps doing so
    /// on resize.
    void fitToView();
    bool fitted() const { return fitted_; }
    /// Scene units (points) to pixels now shown.
    double zoom() const { return transform().m11(); }
    /// The scale fitToView would choose for a drawing of this size in this view.
    double fitScaleFor(QSizeF drawing) const;

    /// A small machine is shown at most this much enlarged when fitted, so one box does not fill a screen.
    static constexpr double kMaxFitScale = 2.0;

signals:
    /// The viewport changed size; sent before the view fits again, so that a listener can rearrange the
    /// scene for the new shape first.
    void viewportResized(QSize size);

protected:
    bool event(QEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    /// What a key does here: +1 zoom in, -1 zoom out, 0 fit, nothing for other keys.
    static std::optional<int> zoomKey(const QKeyEvent& event);
    bool fitted_ = true;
};

} // namespace dtf::ui
