// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/controller/StateDiagram.h"

#include "ui/ColourPalette.h"
#include "ui/controller/StateDiagramLayout.h"

#include <QGraphicsLineItem>
#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QPainterPath>

#include <cmath>

namespace dtf::ui {

namespace {
int statesDrawn = 0, arrowsDrawn = 0;

QString name(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}
QString number(double v) {
    return QString::number(v, 'g', 3);
}

/// An arrow head at `tip` pointing along `direction`.
QPainterPath arrowHead(QPointF tip, QPointF direction) {
    const double len = std::hypot(direction.x(), direction.y());
    const QPointF u = len > 0 ? direction / len : QPointF(1, 0);
    const QPointF n(-u.y(), u.x());
    QPainterPath p;
    p.moveTo(tip);
    p.lineTo(tip - u * 12 + n * 6);
    p.lineTo(tip - u * 12 - n * 6);
    p.closeSubpath();
    return p;
}

} // namespace

QString behaviourLabel(const sim::Behaviour& b) {
    QString s = name(sim::behaviourName(b.type));
    switch (b.type) {
    case sim::BehaviourType::Exploration:
        s += QStringLiteral("\nτ = %1").arg(b.randomWalkSteps);
        break;
    case sim::BehaviourType::Attraction:
        s += QStringLiteral("\nα = %1").arg(number(b.attraction));
        break;
    case sim::BehaviourType::Repulsion:
        s += QStringLiteral("\nα = %1").arg(number(b.repulsion));
        break;
    case sim::BehaviourType::ColourFollowing:
    case sim::BehaviourType::ColourElusion:
        s += QStringLiteral("\n%1").arg(name(sim::colourName(b.colour)));
        break;
    default:
        break;
    }
    if (b.emitted != sim::Colour::Off) {
        s += QStringLiteral("\nLEDs %1").arg(name(sim::colourName(b.emitted)));
    }
    return s;
}

QString conditionLabel(const sim::Condition& c) {
    QString s = name(sim::conditionName(c.type));
    switch (c.type) {
    case sim::ConditionType::NeighbourCount:
    case sim::ConditionType::InvertedNeighbourCount:
        s += QStringLiteral(" ξ=%1 η=%2").arg(c.threshold).arg(number(c.steepness));
        break;
    case sim::ConditionType::ColourDetection:
        s += QStringLiteral(" %1 β=%2").arg(name(sim::colourName(c.colour)), number(c.probability));
        break;
    default:
        s += QStringLiteral(" β=%1").arg(number(c.probability));
        break;
    }
    return s;
}

QGraphicsRectItem* StateDiagram::item(const sim::StateMachine& machine, const QString& title,
                                      core::MachineRole role) {
    statesDrawn = arrowsDrawn = 0;
    const StateDiagramLayout layout = StateDiagramLayout::of(machine, role);
    auto* root = new QGraphicsRectItem;
    root->setPen(Qt::NoPen);
    root->setFlag(QGraphicsItem::ItemHasNoContents);
    // Room on the left for the entry arrow, and above for the title.
    constexpr double kEntry = 40.0;
    auto* heading = new QGraphicsSimpleTextItem(title, root);
    heading->setFont(QFont(QString(), 11, QFont::Bold));
    const QPointF at = QPointF(kEntry, heading->boundingRect().height() + 10.0) - layout.bounds.topLeft();
    QRectF bounds = heading->boundingRect();
    const QColor ink(30, 30, 30);
    const auto path = [root](const QPainterPath& p, const QPen& pen, const QBrush& brush = Qt::NoBrush) {
        auto* drawn = new QGraphicsPathItem(p, root);
        drawn->setPen(pen);
        drawn->setBrush(brush);
        return drawn;
    };
    for (std::size_t i = 0; i < layout.states.size(); ++i) {
        const QRectF r = layout.states[i].box.translated(at);
        const sim::Behaviour& b = machine.states[i].behaviour;
        auto* rect = new QGraphicsRectItem(r, root);
        rect->setPen(QPen(QColor(40, 40, 40), 2));
        rect->setBrush(b.emitted == sim::Colour::Off ? QColor(250, 250, 245)
                                                     : ColourPalette::led(b.emitted).lighter(170));
        rect->setZValue(2);
        auto* text = new QGraphicsSimpleTextItem(layout.states[i].text, root);
        text->setFont(StateDiagramLayout::stateFont());
        text->setZValue(3);
        text->setPos(r.topLeft() + QPointF(8, 8));
        bounds |= r;
        ++statesDrawn;
    }
    if (!layout.states.empty()) { // the entry arrow into state 0
        const QRectF& first = layout.states[0].box;
        const QPointF to = QPointF(first.left(), first.center().y()) + at;
        const QPointF from = to - QPointF(kEntry - 4.0, 0);
        auto* line = new QGraphicsLineItem(QLineF(from, to - QPointF(10, 0)), root);
        line->setPen(QPen(Qt::black, 2));
        path(arrowHead(to, to - from), QPen(Qt::black), Qt::black);
        bounds |= QRectF(from, to).adjusted(0, -5, 0, 5);
    }
    for (const StateDiagramLayout::Transition& t : layout.transitions) {
        path(t.path.translated(at), QPen(ink, 1.6));
        path(arrowHead(t.tip + at, t.tip - t.tipBase), QPen(ink), ink);
        const QRectF room = t.label.translated(at);
        auto* back = new QGraphicsRectItem(room, root);
        back->setPen(Qt::NoPen);
        back->setBrush(QColor(255, 255, 255, 230));
        back->setZValue(4);
        auto* label = new QGraphicsSimpleTextItem(t.text, root);
        label->setFont(StateDiagramLayout::labelFont());
        label->setBrush(QColor(20, 20, 120));
        label->setPos(room.center() -
                      QPointF(label->boundingRect().width() / 2, label->boundingRect().height() / 2));
        label->setZValue(5);
        bounds |= t.path.translated(at).boundingRect() | room;
        ++arrowsDrawn;
    }
    root->setRect(bounds);
    return root;
}

QRectF StateDiagram::draw(QGraphicsScene& scene, const sim::StateMachine& machine, QPointF origin,
                          const QString& title, core::MachineRole role) {
    QGraphicsRectItem* drawing = item(machine, title, role);
    drawing->setPos(origin);
    scene.addItem(drawing);
    return drawing->sceneBoundingRect();
}

int StateDiagram::lastStates() {
    return statesDrawn;
}

int StateDiagram::lastArrows() {
    return arrowsDrawn;
}

} // namespace dtf::ui
