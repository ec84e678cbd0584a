// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/StartDistribution.h"
#include "sim/arena/FloorPatch.h"
#include "sim/arena/WallSchedule.h"
#include "ui/editor/UndoCommandIds.h"

#include <QUndoCommand>

#include <utility>
#include <vector>

namespace dtf::ui {

class MissionDocument;

/// A new value for one part of the mission being edited, as an undo step. Holds the document and values,
/// never view items. Commands with the same non-zero gesture id merge, so that a drag, pushed on every
/// mouse move, is one undo step; a merge that ends where it began makes the command obsolete.
///
/// `Part` names the part: its Value, how the document reads and writes it, and its command id (one per
/// part, so a merge only ever meets its own kind).
template <typename Part>
class EditMissionPart : public QUndoCommand {
public:
    using Value = typename Part::Value;

    EditMissionPart(MissionDocument* document, Value after, const QString& text, int gesture = 0)
        : QUndoCommand(text), document_(document), before_(Part::read(*document)), after_(std::move(after)),
          gesture_(gesture) {}

    void undo() override { Part::write(*document_, before_); }
    void redo() override { Part::write(*document_, after_); }
    int id() const override { return gesture_ != 0 ? Part::kCommandId : -1; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* o = static_cast<const EditMissionPart*>(other); // same id(): same part
        if (o->gesture_ != gesture_) {
            return false;
        }
        after_ = o->after_;
        setText(o->text());
        setObsolete(before_ == after_);
        return true;
    }

    /// False when `after` equals what the document holds now (nothing to push).
    bool changesAnything() const { return before_ != after_; }

private:
    MissionDocument* document_;
    Value before_, after_;
    int gesture_;
};

/// The floor patches: a patch added, moved, resized, turned, reshaped, renamed, recoloured, reordered or
/// deleted.
struct FloorPart {
    using Value = std::vector<sim::FloorPatch>;
    static constexpr int kCommandId = kEditFloorCommand;
    static Value read(const MissionDocument& d);
    static void write(MissionDocument& d, const Value& v);
};

/// The start: uniform in the arena, in a region (drawn, moved or reshaped), or fixed poses (a pose dragged).
struct StartPart {
    using Value = sim::StartDistribution;
    static constexpr int kCommandId = kEditStartCommand;
    static Value read(const MissionDocument& d);
    static void write(MissionDocument& d, const Value& v);
};

/// The wall schedule: blocks recoloured from a time on, or a change (the cue) moved along the timeline.
struct WallsPart {
    using Value = std::vector<sim::WallSchedule::Event>;
    static constexpr int kCommandId = kEditWallsCommand;
    static Value read(const MissionDocument& d);
    static void write(MissionDocument& d, const Value& v);
};

using EditFloor = EditMissionPart<FloorPart>;
using EditStart = EditMissionPart<StartPart>;
using EditWalls = EditMissionPart<WallsPart>;

} // namespace dtf::ui
