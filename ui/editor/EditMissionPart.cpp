// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/EditMissionPart.h"

#include "ui/document/MissionDocument.h"

namespace dtf::ui {

FloorPart::Value FloorPart::read(const MissionDocument& d) {
    return d.mission().floor;
}

void FloorPart::write(MissionDocument& d, const Value& v) {
    d.setFloor(v);
}

StartPart::Value StartPart::read(const MissionDocument& d) {
    return d.mission().start;
}

void StartPart::write(MissionDocument& d, const Value& v) {
    d.setStart(v);
}

WallsPart::Value WallsPart::read(const MissionDocument& d) {
    return d.mission().walls;
}

void WallsPart::write(MissionDocument& d, const Value& v) {
    d.setWalls(v);
}

} // namespace dtf::ui
