// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/NewMissionDialog.h"

#include "core/mission/MissionFile.h"
#include "ui/document/FileDialogs.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QMessageBox>
#include <QPushButton>

namespace dtf::ui {

NewMissionDialog::NewMissionDialog(const QStringList& subMissionPaths, QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("New mission from two sub-missions"));
    auto* form = new QFormLayout(this);
    for (int place = 0; place < 2; ++place) {
        files_[place] = new QComboBox;
        subs_[place] = new QComboBox;
        for (const QString& p : subMissionPaths) {
            files_[place]->addItem(QFileInfo(p).completeBaseName(), p);
        }
        auto* browse = new QPushButton(tr("Browse…"));
        browse->setToolTip(tr("Any mission file: one of its sub-missions"));
        connect(browse, &QPushButton::clicked, this, [this, place] {
            const QString p = FileDialogs::openFile(this, tr("Mission file"), QString(),
                                                    tr("Mission files (*.json);;All files (*)"));
            if (!p.isEmpty() && !addFile(p, place)) {
                QMessageBox::warning(this, tr("Cannot read the mission"), p);
            }
        });
        connect(files_[place], &QComboBox::currentIndexChanged, this,
                [this, place] { listSubMissions(place); });
        auto* row = new QHBoxLayout;
        row->addWidget(files_[place], 1);
        row->addWidget(subs_[place]);
        row->addWidget(browse);
        form->addRow(place == 0 ? tr("First sub-mission:") : tr("Second sub-mission:"), row);
    }
    if (files_[1]->count() > 1) {
        files_[1]->setCurrentIndex(1);
    }
    listSubMissions(0);
    listSubMissions(1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

bool NewMissionDialog::addFile(const QString& path, int place) {
    try {
        core::MissionFile::load(path.toStdString());
    } catch (const std::exception&) {
        return false;
    }
    for (QComboBox* files : files_) {
        if (files->findData(path) < 0) {
            files->addItem(QFileInfo(path).fileName(), path);
        }
    }
    files_[place]->setCurrentIndex(files_[place]->findData(path));
    return true;
}

void NewMissionDialog::listSubMissions(int place) {
    subs_[place]->clear();
    try {
        const core::Mission m =
            core::MissionFile::load(files_[place]->currentData().toString().toStdString());
        for (const core::SubMission& s : m.subMissions) {
            subs_[place]->addItem(QString::fromStdString(s.label));
        }
    } catch (const std::exception&) {
    }
    subs_[place]->setEnabled(subs_[place]->count() > 1);
}

QString NewMissionDialog::firstPath() const {
    return files_[0]->currentData().toString();
}

QString NewMissionDialog::secondPath() const {
    return files_[1]->currentData().toString();
}

int NewMissionDialog::firstSubMission() const {
    return std::max(0, subs_[0]->currentIndex());
}

int NewMissionDialog::secondSubMission() const {
    return std::max(0, subs_[1]->currentIndex());
}

} // namespace dtf::ui
