// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/math/Vec2.h"

#include <QUndoCommand>

#include <vector>

namespace dtf::ui {

class MissionDocument;

/// New positions for the robots of one demonstration: a drag, a nudge, a mirror or a scatter. Holds the
/// document and indices, never view items. Commands with the same non-zero gesture id merge, so that a drag,
/// pushed on every mouse move, is one undo step; a merge that ends where it began makes the command obsolete.
class MoveRobots : public QUndoCommand {
public:
    MoveRobots(MissionDocument* document, int sub, int demo, std::vector<sim::Vec2> after,
               const QString& text, int gesture = 0);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

    /// False when `after` equals the positions now in the document (nothing to push).
    bool changesAnything() const { return before_ != after_; }

private:
    MissionDocument* document_;
    int sub_, demo_;
    std::vector<sim::Vec2> before_, after_;
    int gesture_;
};

} // namespace dtf::ui
