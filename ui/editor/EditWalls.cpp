// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/EditWalls.h"

#include "ui/document/MissionDocument.h"
#include "ui/editor/UndoCommandIds.h"

namespace dtf::ui {

EditWalls::EditWalls(MissionDocument* document, std::vector<sim::WallSchedule::Event> after,
                     const QString& text, int gesture)
    : QUndoCommand(text), document_(document), before_(document->mission().walls), after_(std::move(after)),
      gesture_(gesture) {
}

void EditWalls::undo() {
    document_->setWalls(before_);
}

void EditWalls::redo() {
    document_->setWalls(after_);
}

int EditWalls::id() const {
    return gesture_ != 0 ? kEditWallsCommand : -1;
}

bool EditWalls::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const EditWalls*>(other); // same id(): same class
    if (o->gesture_ != gesture_) {
        return false;
    }
    after_ = o->after_;
    setText(o->text());
    setObsolete(before_ == after_);
    return true;
}

} // namespace dtf::ui
