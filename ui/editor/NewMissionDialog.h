// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDialog>

class QComboBox;

namespace dtf::ui {

/// "New mission from a sub-mission pair": two sub-mission files (the single sub-missions of the missions
/// folder), first and second; the result is core::Mission::composite of the two.
class NewMissionDialog : public QDialog {
    Q_OBJECT
public:
    NewMissionDialog(const QStringList& subMissionPaths, QWidget* parent = nullptr);
    QString firstPath() const;
    QString secondPath() const;

private:
    QComboBox* first_;
    QComboBox* second_;
};

} // namespace dtf::ui
