// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QUndoCommand>

#include <string>

namespace dtf::ui {

class MissionDocument;

/// A new name and description of the mission.
class RenameMission : public QUndoCommand {
public:
    RenameMission(MissionDocument* document, std::string name, std::string description);
    void undo() override;
    void redo() override;

private:
    MissionDocument* document_;
    std::string nameBefore_, nameAfter_, descriptionBefore_, descriptionAfter_;
};

} // namespace dtf::ui
