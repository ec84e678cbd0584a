// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/Mission.h"

#include <QUndoCommand>

namespace dtf::ui {

class MissionDocument;

/// Adding and removing a demonstration are each other's undo: one base class holds the demonstration while
/// it is out of the document.
class AddRemoveDemonstration : public QUndoCommand {
protected:
    AddRemoveDemonstration(MissionDocument* document, int sub, int index, core::Demonstration demonstration,
                           const QString& text);
    void add();
    void remove();

private:
    MissionDocument* document_;
    int sub_, index_;
    core::Demonstration demonstration_; // empty while it is in the document
};

/// Inserts a demonstration at `index` of sub-mission `sub`.
class AddDemonstration : public AddRemoveDemonstration {
public:
    AddDemonstration(MissionDocument* document, int sub, int index, core::Demonstration demonstration,
                     const QString& text);
    void undo() override { remove(); }
    void redo() override { add(); }
};

/// Removes demonstration `index` of sub-mission `sub`.
class RemoveDemonstration : public AddRemoveDemonstration {
public:
    RemoveDemonstration(MissionDocument* document, int sub, int index);
    void undo() override { add(); }
    void redo() override { remove(); }
};

} // namespace dtf::ui
