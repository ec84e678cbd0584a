// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/RenameMission.h"

#include "ui/document/MissionDocument.h"

namespace dtf::ui {

RenameMission::RenameMission(MissionDocument* document, std::string name, std::string description)
    : QUndoCommand(QStringLiteral("Rename the mission %1").arg(QString::fromStdString(name))),
      document_(document), nameBefore_(document->mission().name), nameAfter_(std::move(name)),
      descriptionBefore_(document->mission().description), descriptionAfter_(std::move(description)) {
}

void RenameMission::undo() {
    document_->setTitle(nameBefore_, descriptionBefore_);
}

void RenameMission::redo() {
    document_->setTitle(nameAfter_, descriptionAfter_);
}

} // namespace dtf::ui
