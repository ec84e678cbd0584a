// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/ArenaScene.h"

#include "ui/arena/ArenaItem.h"
#include "ui/arena/RobotItem.h"
#include "ui/document/MissionDocument.h"
#include "ui/editor/MoveRobots.h"

#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsSceneMouseEvent>
#include <QKeyEvent>
#include <QPainterPath>

#include <utility>

namespace dtf::ui {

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
    robots_.clear();
    ghosts_.clear();
    clear(); // deletes every item
    if (document_ == nullptr) {
        return;
    }
    arenaItem_ = new ArenaItem(document_->arena());
    arenaItem_->setTime(time_);
    addItem(arenaItem_);
    setSceneRect(arenaRect().adjusted(-200, -200, 200, 200));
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
    emit statusMessage(
        tool == Tool::DrawDisc      ? tr("Scatter: press at the centre of a disc and drag its radius")
        : tool == Tool::DrawPolygon ? tr("Scatter: click the corners of a polygon, double-click "
                                         "or Enter to close it, Esc to cancel")
                                    : QString());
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
    if (tool_ == Tool::DrawPolygon) {
        polygon_.push_back(at);
        if (polygonPreview_ == nullptr) {
            polygonPreview_ = addPath(QPainterPath(), QPen(QColor(0, 90, 200), 4.0), QColor(0, 90, 200, 40));
            polygonPreview_->setZValue(20.0);
        }
        event->accept();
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
    if (dragging_) {
        dragging_ = false;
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
    // Arrow keys: 1 cm, with Shift 1 mm.
    const double step = (event->modifiers() & Qt::ShiftModifier) ? 0.001 : 0.01;
    sim::Vec2 d;
    switch (event->key()) {
    case Qt::Key_Left:
        d = {-step, 0.0};
        break;
    case Qt::Key_Right:
        d = {step, 0.0};
        break;
    case Qt::Key_Up:
        d = {0.0, step};
        break;
    case Qt::Key_Down:
        d = {0.0, -step};
        break;
    default:
        QGraphicsScene::keyPressEvent(event);
        return;
    }
    nudgeSelection(d);
    event->accept();
}

} // namespace dtf::ui
