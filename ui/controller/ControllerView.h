// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"

#include <QWidget>

#include <optional>

class QGraphicsItem;
class QGraphicsRectItem;
class QGraphicsScene;
class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace dtf::ui {

class DiagramView;

/// A designed controller: its PFSM as a state diagram, and its AutoMoDe string for the AutoMoDe tooling
/// (shown on demand, copy, export). A switched controller (DTF-2SO, the manual baseline) shows both machines
/// and the switch, one above the other or side by side, whichever shows them larger in the view's shape now.
/// The diagrams are fitted on open; DiagramView zooms and pans them.
class ControllerView : public QWidget {
    Q_OBJECT
public:
    explicit ControllerView(QWidget* parent = nullptr);
    void setController(const core::ControllerDescription& controller, const QString& label);
    /// The AutoMoDe string(s) shown, one line per machine.
    QString automodeText() const;
    /// Writes the string(s) for AutoMoDe (`name`.txt, one machine per line) and the dtf-controller JSON
    /// (`name`.json); returns the files.
    QStringList exportTo(const QString& basePath) const;
    int diagramItemCount() const;
    DiagramView* diagramView() const { return view_; }
    /// Whether a switched controller's machines are shown one above the other (else side by side).
    bool stacked() const { return stacked_; }
    /// Shows or hides the AutoMoDe string and its buttons (hidden where the diagram is all that is wanted,
    /// beside another controller).
    void setStringShown(bool shown);

private:
    /// Places a switched controller's second machine and the switch for the view's size now: stacked or
    /// side by side, by which fits larger. Moves items only; nothing is laid out again.
    void arrange();
    void placeSwitch();
    std::optional<core::ControllerDescription> controller_;
    QGraphicsScene* scene_;
    DiagramView* view_;
    QLabel* title_;
    QPlainTextEdit* text_;
    QPushButton* showText_;
    QPushButton* copy_;
    QPushButton* save_;
    QGraphicsRectItem* first_ = nullptr;
    QGraphicsRectItem* second_ = nullptr;
    QGraphicsItem* switch_ = nullptr;
    bool stacked_ = false;
};

} // namespace dtf::ui
