// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QUndoCommand>

namespace dtf::ui {

class MissionDocument;

/// Moves demonstration `from` to position `to` of the same sub-mission.
class ReorderDemonstration : public QUndoCommand {
public:
    ReorderDemonstration(MissionDocument* document, int sub, int from, int to);
    void undo() override;
    void redo() override;

private:
    MissionDocument* document_;
    int sub_, from_, to_;
};

} // namespace dtf::ui
