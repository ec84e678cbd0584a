// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/ArenaScene.h"

#include "core/mission/MissionRules.h"
#include "core/mission/PatchEdits.h"
#include "sim/robot/Epuck.h"
#include "ui/arena/ArenaItem.h"
#include "ui/arena/RobotItem.h"
#include "ui/arena/StartItem.h"
#include "ui/document/MissionDocument.h"
#include "ui/editor/EditMissionPart.h"
#include "ui/editor/MoveRobots.h"

#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsSceneMouseEvent>
#include <QGraphicsView>
#include <QKeyEvent>
#include <QPainterPath>

#include <cmath>
#include <optional>
#include <utility>

namespace dtf::ui {

namespace {
/// An arrow key's step, 1 cm or with Shift 1 mm; none for any other key.
std::optional<sim::Vec2> arrowNudge(const QKeyEvent* event) {
    const double step = (event->modifiers() & Qt::ShiftModifier) ? 0.001 : 0.01;
    switch (event->key()) {
    case Qt::Key_Left:
        return sim::Vec2{-step, 0.0};
    case Qt::Key_Right:
        return sim::Vec2{step, 0.0};
    case Qt::Key_Up:
        return sim::Vec2{0.0, step};
    case Qt::Key_Down:
        return sim::Vec2{0.0, -step};
    default:
        return std::nullopt;
    }
}
} // namespace

ArenaScene::ArenaScene(QObject* parent) : QGraphicsScene(parent) {
    setItemIndexMethod(QGraphicsScene::NoIndex); // 20 items that move all the time: a BSP tree only costs
}

ArenaScene::~ArenaScene() = default;

void ArenaScene::setDocument(MissionDocument* document) {
    if (document_ != nullptr) {
        disconnect(document_, nullptr, this, nullptr);
    }
    document_ = document;
    sub_ = 0;
    demo_ = -1;
    rebuildArena();
    if (document_ != nullptr) {
        connect(document_, &MissionDocument::robotsChanged, this, [this](int sub, int demo) {
            if (sub == sub_ && demo == demo_) {
                updatePositions();
            } else if (ghostsVisible_ && sub != sub_) {
                rebuildGhosts();
            }
        });
        connect(document_, &MissionDocument::demonstrationsChanged, this, [this](int sub, int) {
            if (sub != sub_ && ghostsVisible_) {
                rebuildGhosts();
            }
        });
        connect(document_, &MissionDocument::floorChanged, this, [this] {
            if (selectedPatch_ >= static_cast<int>(document_->mission().floor.size())) {
                selectPatch(-1);
            }
            arenaItem_->refresh();
            refreshShapes();
        });
        connect(document_, &MissionDocument::wallsChanged, this, [this] { arenaItem_->refresh(); });
        connect(document_, &MissionDocument::startChanged, this, [this] {
            if (startSelected_ && !document_->mission().start.region()) {
                selectStartRegion(false);
            }
            refreshShapes();
        });
        connect(document_, &QObject::destroyed, this, [this] {
            document_ = nullptr;
            rebuildArena();
        });
    }
}

void ArenaScene::showDemonstration(int sub, int demo) {
    const bool subChanged = sub != sub_;
    sub_ = sub;
    demo_ = document_ != nullptr && demo >= 0 && demo < document_->demonstrationCount(sub) ? demo : -1;
    rebuildRobots();
    if (subChanged || (ghostsVisible_ && ghosts_.empty())) {
        rebuildGhosts();
    }
}

void ArenaScene::setGhostsVisible(bool visible) {
    ghostsVisible_ = visible;
    rebuildGhosts();
}

void ArenaScene::setTime(double seconds) {
    time_ = seconds;
    if (arenaItem_ != nullptr) {
        arenaItem_->setTime(seconds);
    }
}

void ArenaScene::rebuildArena() {
    cancelRegion();
    // Forgotten before they go: deleting a selected item emits selectionChanged, whose slots ask us.
    arenaItem_ = nullptr;
    startItem_ = nullptr;
    handles_ = nullptr;
    band_ = nullptr;
    robots_.clear();
    ghosts_.clear();
    selectedPatch_ = -1;
    startSelected_ = false;
    selectedBlocks_.clear();
    arenaDrag_ = Drag::None;
    clear(); // deletes every item
    if (document_ == nullptr) {
        return;
    }
    arenaItem_ = new ArenaItem(document_->arena());
    arenaItem_->setTime(time_);
    addItem(arenaItem_);
    startItem_ = new StartItem(document_->mission().start);
    addItem(startItem_);
    handles_ = new ShapeHandles;
    addItem(handles_);
    setSceneRect(arenaRect().adjusted(-200, -200, 200, 200));
}

void ArenaScene::refreshShapes() {
    if (document_ == nullptr) {
        return;
    }
    if (startItem_->start() != document_->mission().start) {
        startItem_->setStart(document_->mission().start);
    }
    const std::optional<sim::FloorPatch> shape = mode_ == Mode::Arena ? selectedShape() : std::nullopt;
    if (shape != handles_->patch()) {
        handles_->setPatch(shape);
    }
}

std::optional<sim::FloorPatch> ArenaScene::selectedShape() const {
    if (document_ == nullptr) {
        return std::nullopt;
    }
    const core::Mission& m = document_->mission();
    if (selectedPatch_ >= 0 && selectedPatch_ < static_cast<int>(m.floor.size())) {
        return m.floor[static_cast<std::size_t>(selectedPatch_)];
    }
    if (startSelected_ && m.start.region()) {
        return *m.start.region();
    }
    return std::nullopt;
}

void ArenaScene::setMode(Mode mode) {
    cancelRegion();
    tool_ = Tool::Select;
    mode_ = mode;
    dragging_ = false;
    arenaDrag_ = Drag::None;
    clearSelection();
    // The demonstration stays in view, faded and out of the mouse's way, while the arena is edited.
    for (RobotItem* r : robots_) {
        r->setOpacity(mode_ == Mode::Arena ? 0.35 : 1.0);
        r->setAcceptedMouseButtons(mode_ == Mode::Arena ? Qt::NoButton : Qt::AllButtons);
    }
    if (arenaItem_ != nullptr) {
        arenaItem_->setSelectedBlocks(mode_ == Mode::Arena ? selectedBlocks_ : std::set<int>{});
    }
    refreshShapes();
}

void ArenaScene::selectPatch(int index) {
    const int count = document_ != nullptr ? static_cast<int>(document_->mission().floor.size()) : 0;
    const int next = index >= 0 && index < count ? index : -1;
    if (next == selectedPatch_ && (next < 0 || !startSelected_)) {
        return;
    }
    selectedPatch_ = next;
    if (next >= 0) {
        startSelected_ = false;
    }
    refreshShapes();
    emit patchSelectionChanged(selectedPatch_);
}

void ArenaScene::selectStartRegion(bool selected) {
    selected = selected && document_ != nullptr && document_->mission().start.region().has_value();
    if (selected == startSelected_) {
        return;
    }
    startSelected_ = selected;
    if (selected) {
        selectedPatch_ = -1;
    }
    refreshShapes();
    emit patchSelectionChanged(selectedPatch_);
}

void ArenaScene::selectBlocks(const std::set<int>& blocks) {
    if (blocks == selectedBlocks_) {
        return;
    }
    selectedBlocks_ = blocks;
    if (arenaItem_ != nullptr) {
        arenaItem_->setSelectedBlocks(mode_ == Mode::Arena ? selectedBlocks_ : std::set<int>{});
    }
    emit blockSelectionChanged();
}

double ArenaScene::pixelsPerUnit() const {
    const QList<QGraphicsView*> v = views();
    return v.isEmpty() ? 1.0 : std::max(1e-6, v.first()->transform().m11());
}

void ArenaScene::rebuildRobots() {
    const std::vector<RobotItem*> old = std::exchange(robots_, {});
    for (RobotItem* r : old) {
        delete r;
    }
    dragging_ = false;
    if (document_ == nullptr || demo_ < 0) {
        return;
    }
    const auto& positions = document_->robots(sub_, demo_);
    for (std::size_t i = 0; i < positions.size(); ++i) {
        auto* item = new RobotItem(static_cast<int>(i), false);
        item->setPos(toScene(positions[i]));
        if (mode_ == Mode::Arena) {
            item->setOpacity(0.35);
            item->setAcceptedMouseButtons(Qt::NoButton);
        }
        addItem(item);
        robots_.push_back(item);
    }
}

void ArenaScene::rebuildGhosts() {
    const std::vector<RobotItem*> old = std::exchange(ghosts_, {});
    for (RobotItem* r : old) {
        delete r;
    }
    if (document_ == nullptr || !ghostsVisible_) {
        return;
    }
    for (int s = 0; s < document_->subMissionCount(); ++s) {
        if (s == sub_) {
            continue;
        }
        for (int d = 0; d < document_->demonstrationCount(s); ++d) {
            const auto& positions = document_->robots(s, d);
            for (std::size_t i = 0; i < positions.size(); ++i) {
                auto* item = new RobotItem(static_cast<int>(i), true);
                item->setPos(toScene(positions[i]));
                addItem(item);
                ghosts_.push_back(item);
            }
        }
    }
}

void ArenaScene::updatePositions() {
    const auto& positions = document_->robots(sub_, demo_);
    if (positions.size() != robots_.size()) {
        rebuildRobots();
        return;
    }
    for (std::size_t i = 0; i < positions.size(); ++i) {
        robots_[i]->setPos(toScene(positions[i]));
    }
}

void ArenaScene::setTool(Tool tool) {
    cancelRegion();
    tool_ = tool;
    emit statusMessage(tool == Tool::DrawDisc ? tr("Press at the centre of a disc and drag its radius")
                       : tool == Tool::DrawRectangle
                           ? tr("Press at a corner of a rectangle and drag to the opposite corner")
                       : tool == Tool::DrawPolygon ? tr("Click the corners of a polygon, double-click "
                                                        "or Enter to close it, Esc to cancel")
                                                   : QString());
    emit toolChanged(tool);
}

std::vector<int> ArenaScene::selectedRobots() const {
    std::vector<int> out;
    for (const RobotItem* r : robots_) {
        if (r->isSelected()) {
            out.push_back(r->index());
        }
    }
    return out;
}

void ArenaScene::selectRobots(const std::vector<int>& indices) {
    clearSelection();
    for (int i : indices) {
        if (RobotItem* r = robotItem(i)) {
            r->setSelected(true);
        }
    }
}

RobotItem* ArenaScene::robotItem(int index) const {
    return index >= 0 && index < static_cast<int>(robots_.size()) ? robots_[static_cast<std::size_t>(index)]
                                                                  : nullptr;
}

QRectF ArenaScene::arenaRect() const {
    return arenaItem_ != nullptr ? arenaItem_->boundingRect() : QRectF(-1100, -1000, 2200, 2000);
}

void ArenaScene::nudgeSelection(sim::Vec2 delta) {
    const std::vector<int> moving = selectedRobots();
    if (document_ == nullptr || demo_ < 0 || moving.empty()) {
        return;
    }
    const core::GroupMove m =
        core::moveRobots(document_->arena(), document_->robots(sub_, demo_), moving, delta);
    auto command =
        std::make_unique<MoveRobots>(document_, sub_, demo_, m.robots,
                                     moving.size() == 1 ? tr("Nudge robot %1").arg(moving[0] + 1)
                                                        : tr("Nudge %1 robots").arg(moving.size()));
    if (command->changesAnything()) {
        document_->undoStack()->push(command.release());
    }
    emit statusMessage(m.reason.empty() ? QString() : QString::fromStdString(m.reason));
}

void ArenaScene::mousePressEvent(QGraphicsSceneMouseEvent* event) {
    dragging_ = false; // a release lost to a dialog or a focus change ends the drag before
    if (document_ == nullptr || event->button() != Qt::LeftButton) {
        QGraphicsScene::mousePressEvent(event);
        return;
    }
    const sim::Vec2 at = fromScene(event->scenePos());
    if (tool_ == Tool::DrawDisc) {
        discCentre_ = at;
        discPreview_ = addEllipse(QRectF(event->scenePos(), QSizeF(0, 0)), QPen(QColor(0, 90, 200), 4.0),
                                  QColor(0, 90, 200, 40));
        discPreview_->setZValue(20.0);
        event->accept();
        return;
    }
    if (tool_ == Tool::DrawRectangle) {
        discCentre_ = at; // the first corner
        rectanglePreview_ = addRect(QRectF(event->scenePos(), QSizeF(0, 0)), QPen(QColor(0, 90, 200), 4.0),
                                    QColor(0, 90, 200, 40));
        rectanglePreview_->setZValue(20.0);
        event->accept();
        return;
    }
    if (tool_ == Tool::DrawPolygon) {
        polygon_.push_back(at);
        if (polygonPreview_ == nullptr) {
            polygonPreview_ = addPath(QPainterPath(), QPen(QColor(0, 90, 200), 4.0), QColor(0, 90, 200, 40));
            polygonPreview_->setZValue(20.0);
        }
        event->accept();
        return;
    }
    if (mode_ == Mode::Arena) {
        arenaPress(event);
        return;
    }
    RobotItem* hit = nullptr;
    for (QGraphicsItem* item : items(event->scenePos())) {
        if (item->type() == RobotItem::Type && !static_cast<RobotItem*>(item)->isGhost()) {
            hit = static_cast<RobotItem*>(item);
            break;
        }
    }
    if (hit == nullptr || demo_ < 0) {
        QGraphicsScene::mousePressEvent(event); // clears the selection; the view starts a rubber band
        return;
    }
    if (event->modifiers() & Qt::ControlModifier) {
        hit->setSelected(!hit->isSelected());
    } else if (!hit->isSelected()) {
        clearSelection();
        hit->setSelected(true);
    }
    dragMoving_ = selectedRobots();
    dragging_ = !dragMoving_.empty();
    dragStart_ = document_->robots(sub_, demo_);
    pressPoint_ = event->scenePos();
    ++gesture_;
    event->accept();
}

void ArenaScene::mouseMoveEvent(QGraphicsSceneMouseEvent* event) {
    if (tool_ == Tool::DrawDisc && discPreview_ != nullptr) {
        const double r = 1000.0 * (fromScene(event->scenePos()) - discCentre_).length();
        const QPointF c = toScene(discCentre_);
        discPreview_->setRect(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r));
        return;
    }
    if (tool_ == Tool::DrawRectangle && rectanglePreview_ != nullptr) {
        rectanglePreview_->setRect(QRectF(toScene(discCentre_), event->scenePos()).normalized());
        return;
    }
    if (tool_ == Tool::DrawPolygon && polygonPreview_ != nullptr && !polygon_.empty()) {
        QPainterPath path(toScene(polygon_[0]));
        for (std::size_t i = 1; i < polygon_.size(); ++i) {
            path.lineTo(toScene(polygon_[i]));
        }
        path.lineTo(event->scenePos());
        polygonPreview_->setPath(path);
        return;
    }
    if (dragging_ && (event->buttons() & Qt::LeftButton)) {
        dragTo(event->scenePos());
        event->accept();
        return;
    }
    if (mode_ == Mode::Arena && arenaDrag_ != Drag::None && (event->buttons() & Qt::LeftButton)) {
        arenaMove(event);
        event->accept();
        return;
    }
    QGraphicsScene::mouseMoveEvent(event);
}

void ArenaScene::dragTo(QPointF scenePos) {
    const sim::Vec2 delta = fromScene(scenePos) - fromScene(pressPoint_);
    const sim::Arena& arena = document_->arena();
    std::vector<sim::Vec2> after;
    std::string reason;
    if (dragMoving_.size() == 1) {
        const int i = dragMoving_[0];
        const core::Placement p =
            core::placeRobot(arena, dragStart_, i, dragStart_[static_cast<std::size_t>(i)] + delta);
        after = dragStart_;
        after[static_cast<std::size_t>(i)] = p.position;
        reason = p.reason.empty() ? "" : "robot " + std::to_string(i + 1) + " " + p.reason;
    } else {
        core::GroupMove m = core::moveRobots(arena, dragStart_, dragMoving_, delta);
        after = std::move(m.robots);
        reason = std::move(m.reason);
    }
    auto command =
        std::make_unique<MoveRobots>(document_, sub_, demo_, std::move(after),
                                     dragMoving_.size() == 1 ? tr("Move robot %1").arg(dragMoving_[0] + 1)
                                                             : tr("Move %1 robots").arg(dragMoving_.size()),
                                     gesture_);
    if (command->changesAnything()) {
        document_->undoStack()->push(command.release());
    }
    if (!reason.empty()) {
        emit statusMessage(QString::fromStdString(reason));
    } else if (dragMoving_.size() == 1) {
        const sim::Vec2 p = document_->robots(sub_, demo_)[static_cast<std::size_t>(dragMoving_[0])];
        emit statusMessage(
            tr("robot %1 at (%2, %3) m").arg(dragMoving_[0] + 1).arg(p.x, 0, 'f', 3).arg(p.y, 0, 'f', 3));
    } else {
        emit statusMessage(QString());
    }
}

void ArenaScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
    if (tool_ == Tool::DrawDisc && discPreview_ != nullptr) {
        core::Region region;
        region.centre = discCentre_;
        region.radius = (fromScene(event->scenePos()) - discCentre_).length();
        cancelRegion();
        if (region.radius > 0.01) {
            emit regionDrawn(region);
        }
        return;
    }
    if (tool_ == Tool::DrawRectangle && rectanglePreview_ != nullptr) {
        const sim::Vec2 a = discCentre_, b = fromScene(event->scenePos());
        core::Region region;
        region.polygon = {{std::min(a.x, b.x), std::min(a.y, b.y)},
                          {std::max(a.x, b.x), std::min(a.y, b.y)},
                          {std::max(a.x, b.x), std::max(a.y, b.y)},
                          {std::min(a.x, b.x), std::max(a.y, b.y)}};
        cancelRegion();
        if (std::abs(a.x - b.x) > 0.01 && std::abs(a.y - b.y) > 0.01) {
            emit regionDrawn(region);
        }
        return;
    }
    if (dragging_) {
        dragging_ = false;
        event->accept();
        return;
    }
    if (arenaDrag_ != Drag::None) {
        arenaDrag_ = Drag::None;
        delete band_;
        band_ = nullptr;
        event->accept();
        return;
    }
    QGraphicsScene::mouseReleaseEvent(event);
}

void ArenaScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) {
    if (tool_ == Tool::DrawPolygon) {
        finishPolygon();
        event->accept();
        return;
    }
    if (mode_ == Mode::Arena && tool_ == Tool::Select) {
        arenaDoubleClick(event);
        return;
    }
    QGraphicsScene::mouseDoubleClickEvent(event);
}

void ArenaScene::finishPolygon() {
    core::Region region;
    region.polygon = polygon_;
    // A double-click also pressed at its point: drop a repeated last corner.
    while (region.polygon.size() >= 2 &&
           (region.polygon.back() - region.polygon[region.polygon.size() - 2]).length() < 0.005) {
        region.polygon.pop_back();
    }
    cancelRegion();
    if (region.polygon.size() >= 3) {
        emit regionDrawn(region);
    } else {
        emit statusMessage(tr("A polygon needs at least three corners"));
    }
}

void ArenaScene::cancelRegion() {
    delete discPreview_;
    discPreview_ = nullptr;
    delete polygonPreview_;
    polygonPreview_ = nullptr;
    delete rectanglePreview_;
    rectanglePreview_ = nullptr;
    polygon_.clear();
}

void ArenaScene::keyPressEvent(QKeyEvent* event) {
    if (tool_ != Tool::Select) {
        if (event->key() == Qt::Key_Escape) {
            setTool(Tool::Select);
        } else if (tool_ == Tool::DrawPolygon &&
                   (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter)) {
            finishPolygon();
        }
        return;
    }
    if (mode_ == Mode::Arena) {
        if (!arenaKey(event)) {
            QGraphicsScene::keyPressEvent(event);
        }
        return;
    }
    const std::optional<sim::Vec2> d = arrowNudge(event);
    if (!d) {
        QGraphicsScene::keyPressEvent(event);
        return;
    }
    nudgeSelection(*d);
    event->accept();
}

// The arena mode.

void ArenaScene::arenaPress(QGraphicsSceneMouseEvent* event) {
    const QPointF at = event->scenePos();
    const sim::Vec2 where = fromScene(at);
    const core::Mission& m = document_->mission();
    pressPoint_ = at;
    ++gesture_;
    arenaDrag_ = Drag::None;
    event->accept();
    // A handle of the selected shape first: it lies over the patches.
    if (const auto h = handles_->handleAt(at, pixelsPerUnit())) {
        arenaDrag_ = Drag::Handle;
        dragHandle_ = h;
        shapeBefore_ = selectedShape();
        return;
    }
    if (m.start.isFixed()) {
        for (std::size_t i = 0; i < m.start.poses().size(); ++i) {
            if ((m.start.poses()[i].position - where).length() <= sim::epuck::kBodyRadius) {
                arenaDrag_ = Drag::Pose;
                dragPose_ = static_cast<int>(i);
                return;
            }
        }
    }
    if (const int block = arenaItem_->blockAt(at); block >= 0) {
        clickBlock(block, event->modifiers());
        return;
    }
    // The start region by its outline (a few pixels either side), then the topmost patch, then the start
    // region by its inside.
    const auto& region = m.start.region();
    const double reach = 6.0 / pixelsPerUnit() / 1000.0;
    const auto nearOutline = [&](const sim::FloorPatch& p) {
        return p.kind() != sim::FloorPatch::Kind::HalfPlane && !p.contains(where) &&
               p.distance(where) <= reach;
    };
    int hit = -1;
    for (int i = static_cast<int>(m.floor.size()) - 1; i >= 0 && hit < 0; --i) {
        if (m.floor[static_cast<std::size_t>(i)].contains(where)) {
            hit = i;
        }
    }
    if (region && (nearOutline(*region) || (hit < 0 && region->contains(where)))) {
        selectStartRegion(true);
    } else if (hit >= 0) {
        selectPatch(hit);
    } else {
        selectPatch(-1);
        selectStartRegion(false);
        // A rubber band over the ring; Shift or Ctrl adds to the blocks selected.
        bandBefore_ = (event->modifiers() & (Qt::ShiftModifier | Qt::ControlModifier)) ? selectedBlocks_
                                                                                       : std::set<int>{};
        arenaDrag_ = Drag::Band;
        setBand(at, at);
        return;
    }
    arenaDrag_ = Drag::Shape;
    shapeBefore_ = selectedShape();
}

void ArenaScene::arenaMove(QGraphicsSceneMouseEvent* event) {
    const QPointF at = event->scenePos();
    const sim::Vec2 delta = fromScene(at) - fromScene(pressPoint_);
    if (arenaDrag_ == Drag::Band) {
        setBand(pressPoint_, at);
        return;
    }
    if (arenaDrag_ == Drag::Pose) {
        const core::Mission& m = document_->mission();
        std::vector<sim::Pose> poses = m.start.poses();
        std::vector<sim::Vec2> positions;
        for (const sim::Pose& p : poses) {
            positions.push_back(p.position);
        }
        const std::size_t i = static_cast<std::size_t>(dragPose_);
        const core::Placement p = core::placeRobot(document_->arena(), positions, dragPose_, fromScene(at));
        poses[i].position = p.position;
        auto command = std::make_unique<EditStart>(document_, sim::StartDistribution::fixed(poses),
                                                   tr("Move start pose %1").arg(dragPose_ + 1), gesture_);
        if (command->changesAnything()) {
            document_->undoStack()->push(command.release());
        }
        emit statusMessage(
            p.reason.empty()
                ? tr("start pose %1 at (%2, %3) m")
                      .arg(dragPose_ + 1)
                      .arg(p.position.x, 0, 'f', 3)
                      .arg(p.position.y, 0, 'f', 3)
                : tr("start pose %1 %2").arg(dragPose_ + 1).arg(QString::fromStdString(p.reason)));
        return;
    }
    if (!shapeBefore_) {
        return;
    }
    const sim::FloorPatch before = *shapeBefore_;
    const QString what =
        startSelected_ ? tr("start region")
                       : QString::fromStdString(core::patchTitle(document_->mission().floor,
                                                                 static_cast<std::size_t>(selectedPatch_)));
    if (arenaDrag_ == Drag::Shape) {
        editShape([before, delta](double t) { return core::movedPatch(before, delta * t); },
                  tr("Move %1").arg(what), gesture_);
        return;
    }
    const ShapeHandles::Handle h = *dragHandle_;
    switch (h.kind) {
    case ShapeHandles::Kind::Radius: {
        const double r0 = before.radius();
        const double r = (fromScene(at) - before.centre()).length();
        editShape([before, r0, r](double t) { return core::withRadius(before, r0 + t * (r - r0)); },
                  tr("Resize %1").arg(what), gesture_);
        break;
    }
    case ShapeHandles::Kind::Corner: {
        const sim::Vec2 from = before.vertices()[h.index];
        editShape([before, h, from,
                   delta](double t) { return core::withCorner(before, h.index, from + delta * t); },
                  tr("Resize %1").arg(what), gesture_);
        break;
    }
    case ShapeHandles::Kind::Turn: {
        const sim::Vec2 r = fromScene(at) - before.centre();
        double target = std::atan2(r.y, r.x) - M_PI / 2.0;
        if (event->modifiers() & Qt::ShiftModifier) { // in steps of 15 degrees
            target = std::round(target / (M_PI / 12.0)) * (M_PI / 12.0);
        }
        const double a0 = before.angle();
        const double turn = std::remainder(target - a0, 2.0 * M_PI);
        editShape([before, a0, turn](double t) { return core::withAngle(before, a0 + t * turn); },
                  tr("Turn %1").arg(what), gesture_);
        break;
    }
    case ShapeHandles::Kind::Vertex: {
        const sim::Vec2 from = before.vertices()[h.index];
        editShape([before, h, from,
                   delta](double t) { return core::withVertex(before, h.index, from + delta * t); },
                  tr("Move vertex %1 of %2").arg(h.index + 1).arg(what), gesture_);
        break;
    }
    }
}

void ArenaScene::editShape(const std::function<sim::FloorPatch(double)>& edit, const QString& text,
                           int gesture) {
    const core::Mission& m = document_->mission();
    const std::optional<sim::FloorPatch> before = selectedShape();
    if (!before) {
        return;
    }
    if (startSelected_) {
        // All or nothing: whether a region holds the robots is a trial draw, too dear to search along the
        // way.
        try {
            const sim::StartDistribution start = sim::StartDistribution::uniformIn(edit(1.0));
            if (const auto breach = core::startBreach(document_->arena(), start)) {
                emit statusMessage(tr("start region %1").arg(QString::fromStdString(breach->problem)));
                return;
            }
            auto command = std::make_unique<EditStart>(document_, start, text, gesture);
            if (command->changesAnything()) {
                document_->undoStack()->push(command.release());
            }
            emit statusMessage(QString());
        } catch (const std::invalid_argument& e) {
            emit statusMessage(tr("start region: %1").arg(QString::fromUtf8(e.what())));
        }
        return;
    }
    const std::size_t i = static_cast<std::size_t>(selectedPatch_);
    const sim::FloorPatch from = arenaDrag_ != Drag::None && shapeBefore_ ? *shapeBefore_ : *before;
    const core::PatchEdit result = core::farthestAllowed(document_->arena(), from, edit);
    std::vector<sim::FloorPatch> floor = m.floor;
    floor[i] = result.patch;
    auto command = std::make_unique<EditFloor>(document_, std::move(floor), text, gesture);
    if (command->changesAnything()) {
        document_->undoStack()->push(command.release());
    }
    emit statusMessage(result.reason.empty()
                           ? QString()
                           : QString::fromStdString(core::patchTitle(m.floor, i) + " " + result.reason));
}

void ArenaScene::arenaDoubleClick(QGraphicsSceneMouseEvent* event) {
    event->accept();
    const std::optional<sim::FloorPatch> shape = selectedShape();
    if (!shape || shape->kind() != sim::FloorPatch::Kind::Polygon || shape->isRectangle()) {
        return;
    }
    const QPointF at = event->scenePos();
    ++gesture_;
    arenaDrag_ = Drag::None; // the double-click's own press began a drag
    const QString what =
        startSelected_ ? tr("start region")
                       : QString::fromStdString(core::patchTitle(document_->mission().floor,
                                                                 static_cast<std::size_t>(selectedPatch_)));
    if (const auto h = handles_->handleAt(at, pixelsPerUnit()); h && h->kind == ShapeHandles::Kind::Vertex) {
        if (shape->vertices().size() <= 3) {
            emit statusMessage(tr("%1 keeps its three vertices: a polygon needs at least three").arg(what));
            return;
        }
        const std::size_t i = h->index;
        editShape([shape, i](double) { return core::withoutVertex(*shape, i); },
                  tr("Remove vertex %1 of %2").arg(i + 1).arg(what), 0);
        return;
    }
    if (const auto edge = handles_->edgeAt(at, pixelsPerUnit())) {
        const std::size_t i = *edge;
        const sim::Vec2 p = fromScene(at);
        editShape([shape, i, p](double) { return core::withVertexAfter(*shape, i, p); },
                  tr("Add a vertex to %1").arg(what), 0);
    }
}

bool ArenaScene::arenaKey(QKeyEvent* event) {
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && selectedPatch_ >= 0) {
        emit deletePatchRequested();
        return true;
    }
    const std::optional<sim::Vec2> nudge = arrowNudge(event);
    if (!nudge) {
        return false;
    }
    const std::optional<sim::FloorPatch> shape = selectedShape();
    if (!shape) {
        return false;
    }
    const QString what =
        startSelected_ ? tr("start region")
                       : QString::fromStdString(core::patchTitle(document_->mission().floor,
                                                                 static_cast<std::size_t>(selectedPatch_)));
    const sim::FloorPatch before = *shape;
    editShape([before, d = *nudge](double t) { return core::movedPatch(before, d * t); },
              tr("Nudge %1").arg(what), 0);
    return true;
}

void ArenaScene::clickBlock(int block, Qt::KeyboardModifiers modifiers) {
    std::set<int> blocks = selectedBlocks_;
    const int n = static_cast<int>(document_->arena().blocks().size());
    if ((modifiers & Qt::ShiftModifier) && blockAnchor_ >= 0) {
        // From the anchor to this block, the shorter way round the ring.
        const int forward = (block - blockAnchor_ + n) % n;
        const int step = forward <= n - forward ? 1 : -1;
        for (int b = blockAnchor_;; b = (b + step + n) % n) {
            blocks.insert(b);
            if (b == block) {
                break;
            }
        }
    } else if (modifiers & Qt::ControlModifier) {
        if (!blocks.erase(block)) {
            blocks.insert(block);
        }
        blockAnchor_ = block;
    } else {
        blocks = {block};
        blockAnchor_ = block;
    }
    selectBlocks(blocks);
}

void ArenaScene::setBand(QPointF from, QPointF to) {
    const QRectF rect = QRectF(from, to).normalized();
    if (band_ == nullptr) {
        QPen pen(QColor(0, 110, 230), 1.0, Qt::DashLine);
        pen.setCosmetic(true);
        band_ = addRect(rect, pen, QColor(0, 110, 230, 30));
        band_->setZValue(40.0);
    } else {
        band_->setRect(rect);
    }
    std::set<int> blocks = bandBefore_;
    for (int b = 0; b < static_cast<int>(document_->arena().blocks().size()); ++b) {
        if (rect.contains(arenaItem_->blockPoint(b))) {
            blocks.insert(b);
        }
    }
    selectBlocks(blocks);
}

} // namespace dtf::ui
