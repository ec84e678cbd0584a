// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/NewMissionDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>

namespace dtf::ui {

NewMissionDialog::NewMissionDialog(const QStringList& subMissionPaths, QWidget* parent)
    : QDialog(parent), first_(new QComboBox), second_(new QComboBox) {
    setWindowTitle(tr("New mission from a sub-mission pair"));
    for (const QString& p : subMissionPaths) {
        first_->addItem(QFileInfo(p).completeBaseName(), p);
        second_->addItem(QFileInfo(p).completeBaseName(), p);
    }
    if (second_->count() > 1) {
        second_->setCurrentIndex(1);
    }
    auto* form = new QFormLayout(this);
    form->addRow(tr("First sub-mission (0 to 60 s):"), first_);
    form->addRow(tr("Second sub-mission (60 to 120 s):"), second_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

QString NewMissionDialog::firstPath() const {
    return first_->currentData().toString();
}

QString NewMissionDialog::secondPath() const {
    return second_->currentData().toString();
}

} // namespace dtf::ui
