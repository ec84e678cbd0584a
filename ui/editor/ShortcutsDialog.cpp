// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/ShortcutsDialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

namespace dtf::ui {

ShortcutsDialog::ShortcutsDialog(const QList<QAction*>& actions, QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Keyboard and mouse"));
    QList<QPair<QString, QString>> rows;
    for (const QAction* a : actions) {
        if (!a->shortcut().isEmpty()) {
            QString name = a->text();
            name.remove('&');
            rows.append({a->shortcut().toString(QKeySequence::NativeText), name});
        }
    }
    rows.append({tr("Drag a robot"), tr("Move it; it stops at the nearest allowed place")});
    rows.append({tr("Drag on the floor"), tr("Select the robots in a rubber band")});
    rows.append({tr("Ctrl+click"), tr("Add a robot to the selection, or take it out")});
    rows.append({tr("Arrow keys"), tr("Nudge the selected robots by 1 cm (with Shift: 1 mm)")});
    rows.append({tr("Wheel"), tr("Zoom around the mouse")});
    rows.append({tr("Middle drag, or Space + drag"), tr("Pan")});
    auto* table = new QTableWidget(static_cast<int>(rows.size()), 2);
    table->setHorizontalHeaderLabels({tr("Keys"), tr("Does")});
    for (int i = 0; i < rows.size(); ++i) {
        table->setItem(i, 0, new QTableWidgetItem(rows[i].first));
        table->setItem(i, 1, new QTableWidgetItem(rows[i].second));
    }
    table->horizontalHeader()->setStretchLastSection(true);
    table->resizeColumnToContents(0);
    table->verticalHeader()->hide();
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(table);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(560, 520);
}

} // namespace dtf::ui
