// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/MissionBrowser.h"

#include "core/mission/MissionFile.h"

#include <QDir>
#include <QFileInfo>
#include <QHeaderView>
#include <QStyledItemDelegate>

namespace dtf::ui {

namespace {
constexpr int kPathRole = Qt::UserRole + 1;

/// Rows as tall as their description wrapped at its column's width: a tree view asks its delegate for a row's
/// height without saying how wide the column is, so by itself it keeps one line and cuts the rest off.
class WrappingDelegate : public QStyledItemDelegate {
public:
    explicit WrappingDelegate(QTreeView* view) : QStyledItemDelegate(view), view_(view) {}

    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override {
        if (index.column() == 0) { // sized to its names: wrapping it at its own width would never widen it
            return QStyledItemDelegate::sizeHint(option, index);
        }
        QStyleOptionViewItem o = option;
        initStyleOption(&o, index);
        o.rect = QRect(0, 0, view_->header()->sectionSize(index.column()), 1);
        o.features |= QStyleOptionViewItem::WrapText;
        const QWidget* w = view_;
        return w->style()->sizeFromContents(QStyle::CT_ItemViewItem, &o, QSize(), w);
    }

private:
    QTreeView* view_;
};
} // namespace

MissionBrowser::MissionBrowser(QWidget* parent) : QTreeWidget(parent) {
    setHeaderLabels({tr("Mission"), tr("What it asks for")});
    setRootIsDecorated(true);
    // What a mission asks for wraps to the dock's width: in a narrow dock a one-line column cuts it off.
    setWordWrap(true);
    setUniformRowHeights(false);
    setTextElideMode(Qt::ElideNone);
    setItemDelegate(new WrappingDelegate(this));
    // A wider or narrower column re-wraps the text.
    connect(header(), &QHeaderView::sectionResized, this, [this] { scheduleDelayedItemsLayout(); });
    composite_ = new QTreeWidgetItem(this, {tr("Composite missions")});
    subMissions_ = new QTreeWidgetItem(this, {tr("Sub-missions")});
    examples_ = new QTreeWidgetItem(this, {tr("Examples")});
    opened_ = new QTreeWidgetItem(this, {tr("Opened files")});
    for (QTreeWidgetItem* g : {composite_, subMissions_, examples_, opened_}) {
        g->setFlags(Qt::ItemIsEnabled);
        g->setExpanded(true);
    }
    connect(this, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
        const QString path = item->data(0, kPathRole).toString();
        if (!path.isEmpty()) {
            emit openRequested(path);
        }
    });
}

void MissionBrowser::setMissionsFolder(const QString& folder) {
    for (QTreeWidgetItem* g : {composite_, subMissions_, examples_}) {
        qDeleteAll(g->takeChildren());
    }
    QStringList unreadable;
    const QDir dir(folder);
    QFileInfoList files = dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    files += QDir(dir.filePath(QStringLiteral("examples")))
                 .entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    for (const QFileInfo& f : files) {
        try {
            const core::Mission m = core::MissionFile::load(f.absoluteFilePath().toStdString());
            QTreeWidgetItem* group = f.dir() != dir              ? examples_
                                     : m.subMissions.size() == 1 ? subMissions_
                                                                 : composite_;
            QStringList what;
            for (const core::SubMission& s : m.subMissions) {
                what << QString::fromStdString(s.label + ": " + s.description);
            }
            auto* item = new QTreeWidgetItem(
                group, {QString::fromStdString(m.name), what.join(QStringLiteral("; then "))});
            item->setData(0, kPathRole, f.absoluteFilePath());
            item->setToolTip(0, f.absoluteFilePath());
            item->setToolTip(1, QString::fromStdString(m.description));
        } catch (const std::exception& e) {
            unreadable << QString::fromStdString(e.what());
        }
    }
    composite_->setToolTip(0,
                           unreadable.isEmpty() ? folder : tr("Not listed: %1").arg(unreadable.join('\n')));
    resizeColumnToContents(0);
}

void MissionBrowser::addOpenedFile(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    for (int i = 0; i < opened_->childCount(); ++i) {
        if (opened_->child(i)->data(0, kPathRole).toString() == absolute) {
            setCurrentItem(opened_->child(i));
            return;
        }
    }
    auto* item = new QTreeWidgetItem(opened_, {QFileInfo(path).fileName(), QFileInfo(path).absolutePath()});
    item->setData(0, kPathRole, absolute);
    item->setToolTip(0, absolute);
    setCurrentItem(item);
}

QStringList MissionBrowser::paths(const QString& group) const {
    const QTreeWidgetItem* g = group == QLatin1String("composite")      ? composite_
                               : group == QLatin1String("sub-missions") ? subMissions_
                               : group == QLatin1String("examples")     ? examples_
                                                                        : opened_;
    QStringList out;
    for (int i = 0; i < g->childCount(); ++i) {
        out << g->child(i)->data(0, kPathRole).toString();
    }
    return out;
}

} // namespace dtf::ui
