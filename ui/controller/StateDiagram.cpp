// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/controller/StateDiagram.h"

#include "ui/ColourPalette.h"

#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QPainterPath>

#include <cmath>
#include <map>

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

/// Where the segment from the centre of `box` towards `to` leaves the box.
QPointF leaveBox(const QRectF& box, QPointF to) {
    const QPointF c = box.center();
    const QPointF d = to - c;
    const double sx = d.x() != 0 ? (box.width() / 2) / std::abs(d.x()) : 1e9;
    const double sy = d.y() != 0 ? (box.height() / 2) / std::abs(d.y()) : 1e9;
    return c + d * std::min({sx, sy, 1.0});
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

QRectF StateDiagram::draw(QGraphicsScene& scene, const sim::StateMachine& machine, QPointF origin,
                          const QString& title) {
    statesDrawn = arrowsDrawn = 0;
    const int n = static_cast<int>(machine.states.size());
    const double radius = n <= 1 ? 0.0 : 190.0;
    const QSizeF box(150, 74);
    std::vector<QRectF> boxes;
    QRectF bounds(origin, QSizeF(1, 1));
    auto* heading = scene.addSimpleText(title, QFont(QString(), 11, QFont::Bold));
    heading->setPos(origin + QPointF(-radius - box.width() / 2 - 40, -radius - box.height() / 2 - 60));
    bounds |= heading->sceneBoundingRect();
    for (int i = 0; i < n; ++i) {
        // State 0 at the left, the others clockwise.
        const double a = M_PI + 2.0 * M_PI * i / std::max(1, n);
        const QPointF c = origin + QPointF(radius * std::cos(a), -radius * std::sin(a));
        const QRectF r(c - QPointF(box.width() / 2, box.height() / 2), box);
        boxes.push_back(r);
        const sim::Behaviour& b = machine.states[static_cast<std::size_t>(i)].behaviour;
        auto* rect =
            scene.addRect(r, QPen(QColor(40, 40, 40), 2),
                          b.emitted == sim::Colour::Off ? QColor(250, 250, 245)
                                                        : ColourPalette::led(b.emitted).lighter(170));
        rect->setZValue(2);
        auto* text = scene.addSimpleText(QStringLiteral("state %1\n").arg(i) + behaviourLabel(b));
        text->setZValue(3);
        text->setPos(r.topLeft() + QPointF(8, 4));
        bounds |= r;
        ++statesDrawn;
    }
    if (!boxes.empty()) { // the entry arrow into state 0
        const QPointF to(boxes[0].left(), boxes[0].center().y());
        const QPointF from = to - QPointF(40, 0);
        scene.addLine(QLineF(from, to), QPen(Qt::black, 2));
        scene.addPath(arrowHead(to, to - from), QPen(Qt::black), Qt::black);
        bounds |= QRectF(from, to).adjusted(0, -5, 0, 5);
    }
    QFont small;
    small.setPointSizeF(8);
    std::map<std::pair<int, int>, int> parallel; // transitions drawn so far between the same two states
    for (int i = 0; i < n; ++i) {
        const auto& ts = machine.states[static_cast<std::size_t>(i)].transitions;
        for (const sim::Transition& t : ts) {
            const int k = parallel[{i, t.destination}]++;
            const QRectF& from = boxes[static_cast<std::size_t>(i)];
            const QRectF& to = boxes[static_cast<std::size_t>(t.destination)];
            // Curved to the left of the direction of travel, so that i -> j and j -> i do not overlap.
            const QPointF a = from.center(), b = to.center();
            const QPointF d = b - a;
            const QPointF normal(-d.y(), d.x());
            const double len = std::hypot(d.x(), d.y());
            // A second transition between the same states bends further out, so that its label stands apart.
            const QPointF control = (a + b) / 2 + (len > 0 ? normal / len : QPointF()) * (45.0 + 55.0 * k);
            const QPointF start = leaveBox(from, control), end = leaveBox(to, control);
            QPainterPath path(start);
            path.quadTo(control, end);
            scene.addPath(path, QPen(QColor(30, 30, 30), 1.6));
            scene.addPath(arrowHead(end, end - control), QPen(QColor(30, 30, 30)), QColor(30, 30, 30));
            auto* label = scene.addSimpleText(conditionLabel(t.condition), small);
            // Labels of transitions that run side by side sit at different points along them.
            const QPointF mid = path.pointAtPercent(k == 0 ? 0.5 : (k % 2 == 1 ? 0.32 : 0.68));
            label->setPos(mid -
                          QPointF(label->boundingRect().width() / 2, label->boundingRect().height() / 2));
            label->setBrush(QColor(20, 20, 120));
            auto* back = scene.addRect(label->sceneBoundingRect().adjusted(-2, -1, 2, 1), Qt::NoPen,
                                       QColor(255, 255, 255, 220));
            back->setZValue(4);
            label->setZValue(5);
            bounds |= path.boundingRect() | label->sceneBoundingRect();
            ++arrowsDrawn;
        }
    }
    return bounds;
}

double StateDiagram::extent(const sim::StateMachine& machine) {
    return (machine.states.size() <= 1 ? 0.0 : 190.0) + 75.0 + 40.0;
}

int StateDiagram::lastStates() {
    return statesDrawn;
}

int StateDiagram::lastArrows() {
    return arrowsDrawn;
}

} // namespace dtf::ui
