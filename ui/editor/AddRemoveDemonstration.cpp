// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/AddRemoveDemonstration.h"

#include "ui/document/MissionDocument.h"

namespace dtf::ui {

AddRemoveDemonstration::AddRemoveDemonstration(MissionDocument* document, int sub, int index,
                                               core::Demonstration demonstration, const QString& text)
    : QUndoCommand(text), document_(document), sub_(sub), index_(index),
      demonstration_(std::move(demonstration)) {
}

void AddRemoveDemonstration::add() {
    document_->insertDemonstration(sub_, index_, std::move(demonstration_));
    demonstration_ = {};
}

void AddRemoveDemonstration::remove() {
    demonstration_ = document_->takeDemonstration(sub_, index_);
}

AddDemonstration::AddDemonstration(MissionDocument* document, int sub, int index,
                                   core::Demonstration demonstration, const QString& text)
    : AddRemoveDemonstration(document, sub, index, std::move(demonstration), text) {
}

RemoveDemonstration::RemoveDemonstration(MissionDocument* document, int sub, int index)
    : AddRemoveDemonstration(document, sub, index, {},
                             QStringLiteral("Remove demonstration %1").arg(index + 1)) {
}

} // namespace dtf::ui
