// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/controller/ControllerView.h"

#include "core/control/FsmString.h"
#include "ui/controller/DiagramView.h"
#include "ui/controller/StateDiagram.h"
#include "ui/document/FileDialogs.h"

#include <QApplication>
#include <QClipboard>
#include <QFileDialog>
#include <QGraphicsLineItem>
#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainterPath>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSaveFile>
#include <QVBoxLayout>

#include <stdexcept>

namespace dtf::ui {

namespace {
constexpr double kSceneMargin = 8.0; // around the drawings, scene units
} // namespace

ControllerView::ControllerView(QWidget* parent)
    : QWidget(parent), scene_(new QGraphicsScene(this)), view_(new DiagramView(scene_)), title_(new QLabel),
      text_(new QPlainTextEdit), showText_(new QPushButton(tr("AutoMoDe string"))),
      copy_(new QPushButton(tr("Copy AutoMoDe string"))), save_(new QPushButton(tr("Export for AutoMoDe…"))) {
    view_->setToolTip(tr("Wheel or Ctrl++ / Ctrl+- to zoom, drag to pan, Ctrl+0 to fit"));
    connect(view_, &DiagramView::viewportResized, this, [this] { arrange(); });
    text_->setReadOnly(true);
    text_->setMaximumHeight(80);
    text_->setLineWrapMode(QPlainTextEdit::WidgetWidth);
    // The string on demand: the diagram takes the room, a switched controller's labels need it.
    text_->setVisible(false);
    text_->setObjectName(QStringLiteral("automodeString"));
    showText_->setCheckable(true);
    showText_->setToolTip(tr("Show the AutoMoDe string under the diagram"));
    connect(showText_, &QPushButton::toggled, text_, &QWidget::setVisible);
    connect(copy_, &QPushButton::clicked, this,
            [this] { QApplication::clipboard()->setText(automodeText()); });
    connect(save_, &QPushButton::clicked, this, [this] {
        const QString p =
            FileDialogs::saveFile(this, tr("Export controller"), QString(), tr("AutoMoDe string (*.txt)"));
        if (!p.isEmpty()) {
            QString base = p;
            if (base.endsWith(QLatin1String(".txt"))) {
                base.chop(4);
            }
            try {
                const QStringList files = exportTo(base);
                title_->setText(tr("Wrote %1").arg(files.join(QStringLiteral(", "))));
            } catch (const std::exception& e) {
                title_->setText(QString::fromUtf8(e.what()));
            }
        }
    });
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(title_, 1);
    buttons->addWidget(showText_);
    buttons->addWidget(copy_);
    buttons->addWidget(save_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(buttons);
    layout->addWidget(view_, 1);
    layout->addWidget(text_);
    title_->setText(tr("Controller: choose a finished run in the Runs tab."));
}

void ControllerView::setController(const core::ControllerDescription& controller, const QString& label) {
    controller_ = controller;
    scene_->clear();
    first_ = second_ = nullptr;
    switch_ = nullptr;
    stacked_ = false;
    title_->setText(tr("Controller: %1").arg(label));
    if (!controller.switched()) {
        first_ = StateDiagram::item(controller.first, tr("One machine for the whole mission"));
        scene_->addItem(first_);
    } else {
        first_ =
            StateDiagram::item(controller.first, tr("Machine A, sub-mission 1"), core::MachineRole::First);
        second_ = StateDiagram::item(*controller.second, tr("Machine B, sub-mission 2 (after the switch)"),
                                     core::MachineRole::Second);
        scene_->addItem(first_);
        scene_->addItem(second_);
    }
    first_->setPos(-first_->rect().topLeft());
    arrange();
    scene_->setSceneRect(
        scene_->itemsBoundingRect().adjusted(-kSceneMargin, -kSceneMargin, kSceneMargin, kSceneMargin));
    view_->fitToView();
    text_->setPlainText(automodeText());
}

void ControllerView::arrange() {
    if (second_ == nullptr) {
        return;
    }
    constexpr double kBesideGap = 180.0, kBelowGap = 44.0, kMargin = 2 * kSceneMargin;
    const QSizeF a = first_->rect().size(), b = second_->rect().size();
    const QSizeF beside(a.width() + kBesideGap + b.width() + kMargin,
                        std::max(a.height(), b.height()) + kMargin);
    const QSizeF below(std::max(a.width(), b.width()) + kMargin,
                       a.height() + kBelowGap + b.height() + kMargin);
    const bool stack = view_->fitScaleFor(below) > view_->fitScaleFor(beside);
    if (switch_ != nullptr && stack == stacked_) {
        return;
    }
    stacked_ = stack;
    const QPointF at = stacked_ ? QPointF(0, a.height() + kBelowGap) : QPointF(a.width() + kBesideGap, 0);
    second_->setPos(at - second_->rect().topLeft());
    placeSwitch();
    scene_->setSceneRect(
        scene_->itemsBoundingRect().adjusted(-kSceneMargin, -kSceneMargin, kSceneMargin, kSceneMargin));
    view_->fitToView(); // a new arrangement starts fitted, whatever the zoom was
}

void ControllerView::placeSwitch() {
    delete switch_;
    const QRectF a = first_->sceneBoundingRect(), b = second_->sceneBoundingRect();
    auto* root = new QGraphicsRectItem;
    root->setPen(Qt::NoPen);
    root->setFlag(QGraphicsItem::ItemHasNoContents);
    // The hard-coded switch between the machines: across the gap, from the first to the second.
    const QPointF from =
        stacked_ ? QPointF(a.left() + 60, a.bottom() + 6) : QPointF(a.right() + 20, a.center().y());
    const QPointF to = stacked_ ? QPointF(from.x(), b.top() - 6) : QPointF(b.left() - 20, from.y());
    const QColor blue(0, 70, 200);
    auto* line = new QGraphicsLineItem(QLineF(from, to), root);
    line->setPen(QPen(blue, 3, Qt::DashLine));
    const QPointF back = stacked_ ? QPointF(0, -14) : QPointF(-14, 0),
                  side = stacked_ ? QPointF(7, 0) : QPointF(0, 7);
    QPainterPath head;
    head.moveTo(to);
    head.lineTo(to + back - side);
    head.lineTo(to + back + side);
    head.closeSubpath();
    auto* arrow = new QGraphicsPathItem(head, root);
    arrow->setPen(QPen(blue));
    arrow->setBrush(blue);
    auto* t =
        new QGraphicsSimpleTextItem(stacked_ ? tr("switch for good when the camera sees a blue wall block")
                                             : tr("switch for good\nwhen the camera sees\na blue wall block"),
                                    root);
    t->setFont(QFont(QString(), 9));
    t->setBrush(blue);
    const QSizeF ts = t->boundingRect().size();
    t->setPos(stacked_ ? (from + to) / 2 + QPointF(14, -ts.height() / 2)
                       : (from + to) / 2 - QPointF(ts.width() / 2, ts.height() + 6));
    root->setRect(root->childrenBoundingRect());
    scene_->addItem(root);
    switch_ = root;
}

void ControllerView::setStringShown(bool shown) {
    text_->setVisible(shown && showText_->isChecked());
    showText_->setVisible(shown);
    copy_->setVisible(shown);
    save_->setVisible(shown);
}

QString ControllerView::automodeText() const {
    if (!controller_) {
        return {};
    }
    QString s = QString::fromStdString(core::formatFsmString(controller_->first));
    if (controller_->second) {
        s += '\n' + QString::fromStdString(core::formatFsmString(*controller_->second));
    }
    return s;
}

QStringList ControllerView::exportTo(const QString& basePath) const {
    if (!controller_) {
        return {};
    }
    QSaveFile txt(basePath + QStringLiteral(".txt"));
    const QByteArray text = automodeText().toUtf8() + '\n';
    if (!txt.open(QIODevice::WriteOnly) || txt.write(text) != text.size() || !txt.commit()) {
        throw std::runtime_error("cannot write " + (basePath + QStringLiteral(".txt")).toStdString());
    }
    controller_->save((basePath + QStringLiteral(".json")).toStdString());
    return {basePath + QStringLiteral(".txt"), basePath + QStringLiteral(".json")};
}

int ControllerView::diagramItemCount() const {
    return static_cast<int>(scene_->items().size());
}

} // namespace dtf::ui
