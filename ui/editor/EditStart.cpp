// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/EditStart.h"

#include "ui/document/MissionDocument.h"
#include "ui/editor/UndoCommandIds.h"

namespace dtf::ui {

EditStart::EditStart(MissionDocument* document, sim::StartDistribution after, const QString& text,
                     int gesture)
    : QUndoCommand(text), document_(document), before_(document->mission().start), after_(std::move(after)),
      gesture_(gesture) {
}

void EditStart::undo() {
    document_->setStart(before_);
}

void EditStart::redo() {
    document_->setStart(after_);
}

int EditStart::id() const {
    return gesture_ != 0 ? kEditStartCommand : -1;
}

bool EditStart::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const EditStart*>(other); // same id(): same class
    if (o->gesture_ != gesture_) {
        return false;
    }
    after_ = o->after_;
    setText(o->text());
    setObsolete(before_ == after_);
    return true;
}

} // namespace dtf::ui
