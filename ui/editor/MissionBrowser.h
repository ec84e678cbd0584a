// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QTreeWidget>

namespace dtf::ui {

/// The missions at hand: the composite missions and the sub-missions of a missions folder (by what each
/// file holds, not by its name), the examples in its examples/ folder (missions made with the arena
/// editor), and the files opened in this session. Activating one asks to open it.
class MissionBrowser : public QTreeWidget {
    Q_OBJECT
public:
    explicit MissionBrowser(QWidget* parent = nullptr);

    /// Lists the mission files of folder (unreadable ones are left out, with a tooltip on the group).
    void setMissionsFolder(const QString& folder);
    /// Adds a file to "Opened files" (once) and marks it as the current one.
    void addOpenedFile(const QString& path);
    /// The paths listed under a group ("composite", "sub-missions", "examples", "opened").
    QStringList paths(const QString& group) const;

signals:
    void openRequested(const QString& path);

private:
    QTreeWidgetItem* composite_;
    QTreeWidgetItem* subMissions_;
    QTreeWidgetItem* examples_;
    QTreeWidgetItem* opened_;
};

} // namespace dtf::ui
