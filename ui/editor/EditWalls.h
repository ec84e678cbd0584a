// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/arena/WallSchedule.h"

#include <QUndoCommand>

#include <vector>

namespace dtf::ui {

class MissionDocument;

/// A new wall schedule: blocks recoloured from a time on, or a change (the cue) moved along the timeline.
/// Holds the document and values, never view items. Commands with the same non-zero gesture id merge, so that
/// a drag, pushed on every mouse move, is one undo step; a merge that ends where it began makes the command
/// obsolete.
class EditWalls : public QUndoCommand {
public:
    EditWalls(MissionDocument* document, std::vector<sim::WallSchedule::Event> after, const QString& text,
              int gesture = 0);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

    /// False when `after` equals what the document holds now (nothing to push).
    bool changesAnything() const { return before_ != after_; }

private:
    MissionDocument* document_;
    std::vector<sim::WallSchedule::Event> before_, after_;
    int gesture_;
};

} // namespace dtf::ui
