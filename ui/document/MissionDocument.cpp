// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/document/MissionDocument.h"

#include "core/mission/MissionFile.h"

#include <QFileInfo>

#include <stdexcept>

namespace dtf::ui {

MissionDocument::MissionDocument(core::Mission mission, QString filePath, QObject* parent)
    : QObject(parent), mission_(std::move(mission)), arena_(mission_.arena()),
      filePath_(std::move(filePath)) {
    connect(&undoStack_, &QUndoStack::cleanChanged, this, [this] { emit modifiedChanged(isModified()); });
}

std::unique_ptr<MissionDocument> MissionDocument::load(const QString& path) {
    core::Mission m = core::MissionFile::load(path.toStdString());
    return std::make_unique<MissionDocument>(std::move(m), QFileInfo(path).absoluteFilePath());
}

void MissionDocument::save(const QString& path) {
    try {
        core::MissionFile::save(mission_, path.toStdString());
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("cannot save ") + path.toStdString() + ": " + e.what());
    }
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (absolute != filePath_) {
        filePath_ = absolute;
        emit filePathChanged(filePath_);
    }
    const bool wasModified = isModified();
    restored_ = false;
    undoStack_.setClean();
    if (wasModified) {
        emit modifiedChanged(false);
    }
}

QString MissionDocument::displayName() const {
    return filePath_.isEmpty() ? QStringLiteral("untitled") : QFileInfo(filePath_).fileName();
}

void MissionDocument::markRestored() {
    restored_ = true;
    emit modifiedChanged(true);
}

int MissionDocument::demonstrationCount(int sub) const {
    return static_cast<int>(mission_.subMissions.at(static_cast<std::size_t>(sub)).demonstrations.size());
}

const std::vector<sim::Vec2>& MissionDocument::robots(int sub, int demo) const {
    return mission_.subMissions.at(static_cast<std::size_t>(sub))
        .demonstrations.at(static_cast<std::size_t>(demo))
        .robots;
}

core::SubMission& MissionDocument::subMission(int sub) {
    return mission_.subMissions.at(static_cast<std::size_t>(sub));
}

void MissionDocument::setRobots(int sub, int demo, const std::vector<sim::Vec2>& robots) {
    subMission(sub).demonstrations.at(static_cast<std::size_t>(demo)).robots = robots;
    emit robotsChanged(sub, demo);
    emit contentChanged();
}

void MissionDocument::insertDemonstration(int sub, int index, core::Demonstration d) {
    auto& list = subMission(sub).demonstrations;
    list.insert(list.begin() + index, std::move(d));
    emit demonstrationsChanged(sub, index);
    emit contentChanged();
}

core::Demonstration MissionDocument::takeDemonstration(int sub, int index) {
    auto& list = subMission(sub).demonstrations;
    core::Demonstration d = std::move(list.at(static_cast<std::size_t>(index)));
    list.erase(list.begin() + index);
    emit demonstrationsChanged(sub, std::min(index, static_cast<int>(list.size()) - 1));
    emit contentChanged();
    return d;
}

void MissionDocument::moveDemonstration(int sub, int from, int to) {
    auto& list = subMission(sub).demonstrations;
    core::Demonstration d = std::move(list.at(static_cast<std::size_t>(from)));
    list.erase(list.begin() + from);
    list.insert(list.begin() + to, std::move(d));
    emit demonstrationsChanged(sub, to);
    emit contentChanged();
}

void MissionDocument::setFloor(std::vector<sim::FloorPatch> floor) {
    mission_.floor = std::move(floor);
    // Without the floor cache: the editor never reads the ground, and building it was most of a drag's step.
    arena_.setPatches(mission_.floor, false);
    emit floorChanged();
    emit contentChanged();
}

void MissionDocument::setWalls(std::vector<sim::WallSchedule::Event> walls) {
    mission_.walls = std::move(walls);
    arena_.setSchedule(sim::WallSchedule(mission_.walls));
    emit wallsChanged();
    emit contentChanged();
}

void MissionDocument::setStart(sim::StartDistribution start) {
    mission_.start = std::move(start);
    emit startChanged();
    emit contentChanged();
}

void MissionDocument::setSubMissions(std::vector<core::SubMission> subMissions, double duration) {
    mission_.subMissions = std::move(subMissions);
    mission_.duration = duration;
    emit subMissionsChanged();
    emit contentChanged();
}

void MissionDocument::setTitle(std::string name, std::string description) {
    mission_.name = std::move(name);
    mission_.description = std::move(description);
    emit titleChanged();
    emit contentChanged();
}

} // namespace dtf::ui
