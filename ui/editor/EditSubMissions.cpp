// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/EditSubMissions.h"

#include "ui/document/MissionDocument.h"

namespace dtf::ui {

EditSubMissions::EditSubMissions(MissionDocument* document, std::vector<core::SubMission> after,
                                 double duration, const QString& text)
    : QUndoCommand(text), document_(document), before_(document->mission().subMissions),
      after_(std::move(after)), durationBefore_(document->mission().duration), durationAfter_(duration) {
}

void EditSubMissions::undo() {
    document_->setSubMissions(before_, durationBefore_);
}

void EditSubMissions::redo() {
    document_->setSubMissions(after_, durationAfter_);
}

} // namespace dtf::ui
