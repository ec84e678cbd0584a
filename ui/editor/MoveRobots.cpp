// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/MoveRobots.h"

#include "ui/document/MissionDocument.h"
#include "ui/editor/UndoCommandIds.h"

namespace dtf::ui {

MoveRobots::MoveRobots(MissionDocument* document, int sub, int demo, std::vector<sim::Vec2> after,
                       const QString& text, int gesture)
    : QUndoCommand(text), document_(document), sub_(sub), demo_(demo), before_(document->robots(sub, demo)),
      after_(std::move(after)), gesture_(gesture) {
}

void MoveRobots::undo() {
    document_->setRobots(sub_, demo_, before_);
}

void MoveRobots::redo() {
    document_->setRobots(sub_, demo_, after_);
}

int MoveRobots::id() const {
    return gesture_ != 0 ? kMoveRobotsCommand : -1;
}

bool MoveRobots::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const MoveRobots*>(other); // same id(): same class
    if (o->gesture_ != gesture_ || o->sub_ != sub_ || o->demo_ != demo_) {
        return false;
    }
    after_ = o->after_;
    setObsolete(before_ == after_);
    return true;
}

} // namespace dtf::ui
