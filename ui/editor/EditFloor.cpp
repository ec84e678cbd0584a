// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/EditFloor.h"

#include "ui/document/MissionDocument.h"
#include "ui/editor/UndoCommandIds.h"

namespace dtf::ui {

EditFloor::EditFloor(MissionDocument* document, std::vector<sim::FloorPatch> after, const QString& text,
                     int gesture)
    : QUndoCommand(text), document_(document), before_(document->mission().floor), after_(std::move(after)),
      gesture_(gesture) {
}

void EditFloor::undo() {
    document_->setFloor(before_);
}

void EditFloor::redo() {
    document_->setFloor(after_);
}

int EditFloor::id() const {
    return gesture_ != 0 ? kEditFloorCommand : -1;
}

bool EditFloor::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const EditFloor*>(other); // same id(): same class
    if (o->gesture_ != gesture_) {
        return false;
    }
    after_ = o->after_;
    setText(o->text());
    setObsolete(before_ == after_);
    return true;
}

} // namespace dtf::ui
