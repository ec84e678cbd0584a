// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/control/ControllerFile.h"

#include <QWidget>

#include <optional>

class QGraphicsScene;
class QGraphicsView;
class QLabel;
class QPlainTextEdit;

namespace dtf::ui {

/// A designed controller: its PFSM as a state diagram, and its AutoMoDe string for the AutoMoDe tooling
/// (copy, export). A switched controller (DTF-2SO, the manual baseline) shows both machines and the switch.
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

protected:
    void resizeEvent(QResizeEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void fit();
    std::optional<core::ControllerDescription> controller_;
    QGraphicsScene* scene_;
    QGraphicsView* view_;
    QLabel* title_;
    QPlainTextEdit* text_;
};

} // namespace dtf::ui
