// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/ReorderDemonstration.h"

#include "ui/document/MissionDocument.h"

namespace dtf::ui {

ReorderDemonstration::ReorderDemonstration(MissionDocument* document, int sub, int from, int to)
    : QUndoCommand(QStringLiteral("Move demonstration %1 to %2").arg(from + 1).arg(to + 1)),
      document_(document), sub_(sub), from_(from), to_(to) {
}

void ReorderDemonstration::undo() {
    document_->moveDemonstration(sub_, to_, from_);
}

void ReorderDemonstration::redo() {
    document_->moveDemonstration(sub_, from_, to_);
}

} // namespace dtf::ui
