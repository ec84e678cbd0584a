// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDialog>

class QComboBox;

namespace dtf::ui {

/// "New mission from two sub-missions": the first and the second, each a sub-mission of any mission file
/// (the sub-missions of the missions folder are offered; Browse… adds any other file, and a file of two
/// sub-missions offers each); the result is core::Mission::composite of the two.
class NewMissionDialog : public QDialog {
    Q_OBJECT
public:
    NewMissionDialog(const QStringList& subMissionPaths, QWidget* parent = nullptr);
    QString firstPath() const;
    QString secondPath() const;
    /// Which sub-mission of the file (0 for a file of one).
    int firstSubMission() const;
    int secondSubMission() const;
    /// Adds a file to both lists and chooses it for the first (0) or second (1) place; false, naming the
    /// problem, when it does not read.
    bool addFile(const QString& path, int place);

private:
    void listSubMissions(int place);

    QComboBox* files_[2];
    QComboBox* subs_[2];
};

} // namespace dtf::ui
