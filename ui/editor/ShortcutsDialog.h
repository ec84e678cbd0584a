// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDialog>
#include <QList>

class QAction;

namespace dtf::ui {

/// Help > Keyboard and mouse: every action with a shortcut, read from the actions themselves (so the list
/// cannot go stale), and the mouse gestures of the arena view.
class ShortcutsDialog : public QDialog {
    Q_OBJECT
public:
    ShortcutsDialog(const QList<QAction*>& actions, QWidget* parent = nullptr);
};

} // namespace dtf::ui
