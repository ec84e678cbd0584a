// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/controller/ControllerView.h"

#include "core/control/FsmString.h"
#include "ui/controller/StateDiagram.h"
#include "ui/document/FileDialogs.h"

#include <QApplication>
#include <QClipboard>
#include <QFileDialog>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsView>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainterPath>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSaveFile>
#include <QVBoxLayout>

#include <stdexcept>

namespace dtf::ui {

ControllerView::ControllerView(QWidget* parent)
    : QWidget(parent), scene_(new QGraphicsScene(this)), view_(new QGraphicsView(scene_)), title_(new QLabel),
      text_(new QPlainTextEdit) {
    view_->setRenderHint(QPainter::Antialiasing);
    view_->setBackgroundBrush(Qt::white);
    text_->setReadOnly(true);
    text_->setMaximumHeight(80);
    text_->setLineWrapMode(QPlainTextEdit::WidgetWidth);
    auto* copy = new QPushButton(tr("Copy AutoMoDe string"));
    connect(copy, &QPushButton::clicked, this,
            [this] { QApplication::clipboard()->setText(automodeText()); });
    auto* save = new QPushButton(tr("Export for AutoMoDe…"));
    connect(save, &QPushButton::clicked, this, [this] {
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
    buttons->addWidget(copy);
    buttons->addWidget(save);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(buttons);
    layout->addWidget(view_, 1);
    layout->addWidget(text_);
    title_->setText(tr("Controller: choose a finished run in the Runs tab."));
}

void ControllerView::setController(const core::ControllerDescription& controller, const QString& label) {
    controller_ = controller;
    scene_->clear();
    title_->setText(tr("Controller: %1").arg(label));
    if (!controller.switched()) {
        StateDiagram::draw(*scene_, controller.first, QPointF(0, 0), tr("One machine for the whole mission"));
    } else {
        const QRectF a = StateDiagram::draw(*scene_, controller.first, QPointF(0, 0), tr("Sub-mission 1"));
        const QRectF b =
            StateDiagram::draw(*scene_, *controller.second, QPointF(a.right() + 240, 0), tr("Sub-mission 2"));
        // The hard-coded switch between them, half-way down the first drawing.
        const double y = a.center().y();
        const QPointF from(a.right() + 20, y), to(b.left() - 20, y);
        QPen pen(QColor(0, 70, 200), 3, Qt::DashLine);
        scene_->addLine(QLineF(from, to), pen);
        QPainterPath head;
        head.moveTo(to);
        head.lineTo(to + QPointF(-14, -7));
        head.lineTo(to + QPointF(-14, 7));
        head.closeSubpath();
        scene_->addPath(head, QPen(QColor(0, 70, 200)), QColor(0, 70, 200));
        auto* t = scene_->addSimpleText(tr("switch for good when the\ncamera sees a blue wall block"),
                                        QFont(QString(), 9));
        t->setBrush(QColor(0, 70, 200));
        t->setPos((from + to) / 2 - QPointF(t->boundingRect().width() / 2, t->boundingRect().height() + 6));
    }
    scene_->setSceneRect(scene_->itemsBoundingRect().adjusted(-20, -20, 20, 20));
    fit();
    text_->setPlainText(automodeText());
}

void ControllerView::fit() {
    view_->fitInView(scene_->sceneRect(), Qt::KeepAspectRatio);
    if (view_->transform().m11() > 1.2) { // a small machine at a readable size, not blown up
        view_->resetTransform();
        view_->scale(1.2, 1.2);
    }
}

void ControllerView::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    fit();
}

void ControllerView::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    fit();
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
