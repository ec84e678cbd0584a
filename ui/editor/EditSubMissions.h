// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/mission/Mission.h"

#include <QUndoCommand>

#include <vector>

namespace dtf::ui {

class MissionDocument;

/// New sub-missions and duration: one added or removed (with its demonstrations), or a label, description
/// or end changed. The caller has checked them (core/mission/MissionRules.h, subMissionsBreach).
class EditSubMissions : public QUndoCommand {
public:
    EditSubMissions(MissionDocument* document, std::vector<core::SubMission> after, double duration,
                    const QString& text);
    void undo() override;
    void redo() override;

private:
    MissionDocument* document_;
    std::vector<core::SubMission> before_, after_;
    double durationBefore_, durationAfter_;
};

} // namespace dtf::ui
