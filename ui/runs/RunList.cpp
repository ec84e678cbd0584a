// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/runs/RunList.h"

#include "core/mission/MissionFile.h"
#include "core/mission/MissionIdentity.h"

#include <QDir>
#include <QFileInfo>
#include <QHeaderView>
#include <QKeyEvent>

#include <limits>
#include <set>

namespace dtf::ui {

namespace {
constexpr int kFolderRole = Qt::UserRole + 1;
constexpr int kStateRole = Qt::UserRole + 2;
/// What a column sorts by when it is not its text: the L2 and the date as numbers.
constexpr int kSortRole = Qt::UserRole + 3;
/// The mission's name without the "(edited)" mark, and the method's label: what the filter compares.
constexpr int kMissionRole = Qt::UserRole + 4;
constexpr int kMethodRole = Qt::UserRole + 5;

/// A row that sorts by kSortRole where a column has one: "10.2" after "9.8", and dates as times.
class RunItem : public QTreeWidgetItem {
public:
    using QTreeWidgetItem::QTreeWidgetItem;
    bool operator<(const QTreeWidgetItem& other) const override {
        const int c = treeWidget() != nullptr ? treeWidget()->sortColumn() : 0;
        const QVariant a = data(c, kSortRole), b = other.data(c, kSortRole);
        if (a.isValid() && b.isValid()) {
            return a.toDouble() < b.toDouble();
        }
        if (a.isValid() != b.isValid()) {
            return a.isValid(); // a number before none
        }
        return QString::localeAwareCompare(text(c), other.text(c)) < 0;
    }
};

/// The size and time of each file that says what a run is: when none changed, neither did the run.
QString stampOf(const QString& folder) {
    QString stamp;
    for (const char* name : {"settings.json", "result.json", "failure.json", "mission.json", "timing.json"}) {
        const QFileInfo f(folder + '/' + QLatin1String(name));
        stamp += f.exists() ? QStringLiteral("%1@%2;").arg(f.size()).arg(f.lastModified().toMSecsSinceEpoch())
                            : QStringLiteral("-;");
    }
    return stamp;
}
} // namespace

RunList::RunList(QWidget* parent) : QTreeWidget(parent) {
    setHeaderLabels({tr("Run"), tr("Mission"), tr("Method"), tr("Seed"), tr("State"), tr("L2"), tr("Date")});
    setRootIsDecorated(false);
    setUniformRowHeights(true);
    setSelectionMode(QAbstractItemView::ExtendedSelection);
    setSortingEnabled(true);
    sortByColumn(RunColumn, Qt::AscendingOrder);
    headerItem()->setToolTip(L2Column, tr("The fresh-seed L2 of a finished design (lower is better)"));
    headerItem()->setToolTip(DateColumn, tr("When the design finished, or began when it has not"));
    connect(this, &QTreeWidget::itemActivated, this,
            [this](QTreeWidgetItem* item) { emit runActivated(item->data(0, kFolderRole).toString()); });
}

void RunList::keyPressEvent(QKeyEvent* e) {
    if (e->matches(QKeySequence::Delete)) {
        emit deleteRequested();
        return;
    }
    QTreeWidget::keyPressEvent(e);
}

void RunList::setBundledMissions(const QString& folder) {
    bundled_ = folder;
    bundledIdentity_.clear();
    known_.clear(); // the "(edited)" marks change
    refresh();
}

bool RunList::isBundled(const std::string& name, const std::string& identity) {
    if (bundled_.isEmpty()) {
        return true; // nothing to compare with: no mark
    }
    auto it = bundledIdentity_.find(name);
    if (it == bundledIdentity_.end()) {
        const QString file = bundled_ + '/' + QString::fromStdString(name) + QStringLiteral(".json");
        std::string id;
        try {
            if (QFileInfo::exists(file)) {
                id = core::missionIdentity(core::MissionFile::load(file.toStdString()));
            }
        } catch (const std::exception&) { // no bundled mission of that name to compare with
        }
        it = bundledIdentity_.emplace(name, id).first;
    }
    return !it->second.empty() && it->second == identity;
}

const RunList::MissionSeen* RunList::missionOf(const core::RunFolder& folder) {
    // Read again only when the file changes: a runs folder of hundreds of designs refreshes at once.
    const QFileInfo file(QString::fromStdString(folder.missionFile()));
    if (!file.exists()) {
        return nullptr;
    }
    const QDateTime modified = file.lastModified();
    auto it = missions_.find(folder.path());
    if (it == missions_.end() || it->second.modified != modified) {
        try {
            const core::Mission m = folder.mission();
            it = missions_
                     .insert_or_assign(folder.path(), MissionSeen{modified, m.name, core::missionIdentity(m)})
                     .first;
        } catch (const std::exception&) {
            return nullptr;
        }
    }
    return &it->second;
}

void RunList::setRoot(const QString& folder) {
    root_ = QDir(folder).absolutePath();
    known_.clear();
    refresh();
}

RunList::Known RunList::read(const QString& folder, const QString& stamp) {
    ++reads_;
    const core::RunFolder run(folder.toStdString());
    Known k;
    k.stamp = stamp;
    try {
        k.settings = run.settings();
    } catch (const std::exception&) { // not yet written, or broken: shown without
    }
    const core::RunState s = run.state();
    k.state = QString::fromUtf8(core::stateKey(s).data());
    switch (s) {
    case core::RunState::Finished:
        try {
            k.l2 = run.result().score.l2;
            k.hasL2 = true;
            k.finished = true;
            k.shown = tr("finished");
            k.date =
                QFileInfo(QString::fromStdString(run.path()) + QStringLiteral("/result.json")).lastModified();
            try {
                k.timing = run.timing();
            } catch (const std::exception&) { // no estimate from it
            }
        } catch (const std::exception& e) {
            k.state = QStringLiteral("failed");
            k.reason = QString::fromUtf8(e.what());
            k.shown = tr("broken: %1").arg(k.reason);
        }
        break;
    case core::RunState::InUse:
    case core::RunState::Running: // held here, but by none of this program's jobs
        // Another process (dtf design, another window) works on it: neither stopped nor failed.
        k.state = QStringLiteral("busy");
        k.shown = tr("in use by %1").arg(QString::fromStdString(run.holder()));
        break;
    case core::RunState::Failed:
        k.reason = QString::fromStdString(run.failure());
        k.shown = tr("failed: %1").arg(k.reason);
        break;
    case core::RunState::Stopped:
    case core::RunState::Empty:
        k.shown = tr("stopped (resumable)");
        break;
    }
    if (!k.date.isValid()) {
        k.date = QFileInfo(folder + QStringLiteral("/settings.json")).lastModified();
    }
    const MissionSeen* mission = missionOf(run);
    k.mission = mission != nullptr ? QString::fromStdString(mission->name) : QString();
    if (k.settings) {
        const bool edited = mission != nullptr && !isBundled(mission->name, mission->identity);
        const QString file = k.settings->missionPath.empty()
                                 ? tr("unsaved edits, not a file")
                                 : QString::fromStdString(k.settings->missionPath);
        k.missionTip = (edited ? tr("Not the bundled mission of this name: ") : QString()) + file;
        k.edited = edited;
    }
    return k;
}

void RunList::refresh(const QStringList& running, const QStringList& queued) {
    reads_ = 0;
    if (root_.isEmpty()) {
        clear();
        items_.clear();
        return;
    }
    QStringList folders;
    for (const core::RunFolder& f : core::RunFolder::under(root_.toStdString())) {
        folders << QString::fromStdString(f.path());
    }
    for (const QString& q : queued + running) { // a job's folder appears when its thread has made it
        if (!folders.contains(q)) {
            folders << q;
        }
    }
    const QString keep = selectedFolder();
    const QStringList keepSelected = selectedFolders();
    // Sorting on while rows change would sort once per change.
    const int sortColumn = header()->sortIndicatorSection();
    const Qt::SortOrder order = header()->sortIndicatorOrder();
    setSortingEnabled(false);
    const bool blocked = blockSignals(true); // the current row stays what it was: no signal for it
    bool changed = false;
    const std::set<QString> present(folders.begin(), folders.end());
    for (auto it = items_.begin(); it != items_.end();) {
        if (present.count(it->first) == 0) {
            delete it->second;
            known_.erase(it->first);
            it = items_.erase(it);
            changed = true;
        } else {
            ++it;
        }
    }
    for (const QString& folder : folders) {
        Known k;
        if (running.contains(folder) || queued.contains(folder)) {
            k = read(folder, QString());
            k.state = running.contains(folder) ? QStringLiteral("running") : QStringLiteral("queued");
            k.shown = running.contains(folder) ? tr("running") : tr("queued");
            k.finished = false;
            k.hasL2 = false;
            known_.erase(folder);
        } else {
            const QString stamp = stampOf(folder);
            const auto seen = known_.find(folder);
            // A finished run changes only with its files; any other is read each time (its lock).
            if (seen != known_.end() && seen->second.finished && seen->second.stamp == stamp) {
                k = seen->second;
            } else {
                k = read(folder, stamp);
                known_[folder] = k;
            }
        }
        QTreeWidgetItem* item = itemOf(folder);
        if (item == nullptr) {
            item = new RunItem(this);
            item->setData(0, kFolderRole, folder);
            item->setText(RunColumn, QDir(root_).relativeFilePath(folder));
            item->setToolTip(RunColumn, folder);
            items_[folder] = item;
            changed = true;
        }
        const QString mission = k.mission + (k.edited ? tr(" (edited)") : QString());
        const QString method =
            k.settings ? QString::fromUtf8(core::methodLabel(k.settings->method).data()) : QString();
        if (item->text(MissionColumn) != mission || item->text(MethodColumn) != method) {
            changed = true;
        }
        item->setText(MissionColumn, mission);
        item->setData(0, kMissionRole, k.mission);
        item->setToolTip(MissionColumn, k.missionTip);
        item->setText(MethodColumn, method);
        item->setData(0, kMethodRole, method);
        item->setText(SeedColumn, k.settings ? QString::number(k.settings->seed) : QString());
        item->setData(SeedColumn, kSortRole,
                      k.settings ? QVariant(static_cast<double>(k.settings->seed)) : QVariant());
        item->setText(StateColumn, k.shown);
        item->setToolTip(StateColumn, k.reason);
        item->setData(0, kStateRole, k.state);
        item->setText(L2Column, k.hasL2 ? QString::number(k.l2, 'f', 3) : QString());
        item->setData(L2Column, kSortRole, k.hasL2 ? QVariant(k.l2) : QVariant());
        item->setText(DateColumn,
                      k.date.isValid() ? k.date.toString(QStringLiteral("yyyy-MM-dd HH:mm")) : QString());
        item->setData(DateColumn, kSortRole,
                      k.date.isValid() ? QVariant(static_cast<double>(k.date.toMSecsSinceEpoch()))
                                       : QVariant());
    }
    setSortingEnabled(true);
    sortByColumn(sortColumn, order);
    applyFilter();
    for (const QString& f : keepSelected) {
        if (QTreeWidgetItem* item = itemOf(f)) {
            item->setSelected(true);
        }
    }
    if (QTreeWidgetItem* item = itemOf(keep)) {
        setCurrentItem(item, 0, QItemSelectionModel::NoUpdate);
    }
    blockSignals(blocked);
    // Told once, after the rows settled: a run removed may have taken the current one or the selection.
    if (selectedFolder() != keep) {
        emit currentItemChanged(currentItem(), nullptr);
    }
    if (selectedFolders() != keepSelected) {
        emit itemSelectionChanged();
    }
    if (changed) {
        for (int c = 0; c < columnCount(); ++c) {
            resizeColumnToContents(c);
        }
        emit runsChanged();
    }
}

QTreeWidgetItem* RunList::itemOf(const QString& folder) const {
    const auto it = items_.find(folder);
    return it == items_.end() ? nullptr : it->second;
}

QString RunList::selectedFolder() const {
    return currentItem() != nullptr ? currentItem()->data(0, kFolderRole).toString() : QString();
}

void RunList::selectFolder(const QString& folder) {
    if (QTreeWidgetItem* item = itemOf(folder)) {
        setCurrentItem(item);
    }
}

QStringList RunList::selectedFolders() const {
    QStringList out;
    for (int i = 0; i < topLevelItemCount(); ++i) {
        if (topLevelItem(i)->isSelected() && !topLevelItem(i)->isHidden()) {
            out << topLevelItem(i)->data(0, kFolderRole).toString();
        }
    }
    return out;
}

QStringList RunList::folders() const {
    QStringList out;
    for (int i = 0; i < topLevelItemCount(); ++i) {
        out << topLevelItem(i)->data(0, kFolderRole).toString();
    }
    return out;
}

QStringList RunList::visibleFolders() const {
    QStringList out;
    for (int i = 0; i < topLevelItemCount(); ++i) {
        if (!topLevelItem(i)->isHidden()) {
            out << topLevelItem(i)->data(0, kFolderRole).toString();
        }
    }
    return out;
}

QString RunList::state(const QString& folder) const {
    const QTreeWidgetItem* item = itemOf(folder);
    return item != nullptr ? item->data(0, kStateRole).toString() : QString();
}

bool RunList::passes(const QTreeWidgetItem* item) const {
    if (!filter_.mission.isEmpty() && item->data(0, kMissionRole).toString() != filter_.mission) {
        return false;
    }
    if (!filter_.method.isEmpty() && item->data(0, kMethodRole).toString() != filter_.method) {
        return false;
    }
    if (!filter_.state.isEmpty() && item->data(0, kStateRole).toString() != filter_.state) {
        return false;
    }
    if (filter_.text.trimmed().isEmpty()) {
        return true;
    }
    for (int c = 0; c < columnCount(); ++c) {
        if (item->text(c).contains(filter_.text.trimmed(), Qt::CaseInsensitive)) {
            return true;
        }
    }
    return false;
}

void RunList::applyFilter() {
    for (int i = 0; i < topLevelItemCount(); ++i) {
        QTreeWidgetItem* item = topLevelItem(i);
        const bool hide = !passes(item);
        if (hide && item->isSelected()) {
            item->setSelected(false); // what is not shown is not acted on
        }
        item->setHidden(hide);
    }
}

void RunList::setFilter(const RunFilter& filter) {
    filter_ = filter;
    applyFilter();
    // The current run stays current while shown; hidden, the first one shown takes its place.
    if (currentItem() == nullptr || currentItem()->isHidden()) {
        QTreeWidgetItem* first = nullptr;
        for (int i = 0; i < topLevelItemCount() && first == nullptr; ++i) {
            if (!topLevelItem(i)->isHidden()) {
                first = topLevelItem(i);
            }
        }
        setCurrentItem(first);
    }
}

QStringList RunList::missions() const {
    std::set<QString> out;
    for (const auto& [folder, item] : items_) {
        if (const QString m = item->data(0, kMissionRole).toString(); !m.isEmpty()) {
            out.insert(m);
        }
    }
    return {out.begin(), out.end()};
}

QStringList RunList::methods() const {
    std::set<QString> out;
    for (const auto& [folder, item] : items_) {
        if (const QString m = item->data(0, kMethodRole).toString(); !m.isEmpty()) {
            out.insert(m);
        }
    }
    return {out.begin(), out.end()};
}

std::vector<RunList::Finished> RunList::finishedWithTiming() const {
    std::vector<Finished> out;
    for (const auto& [folder, k] : known_) {
        if (k.finished && k.settings && k.timing) {
            out.push_back({*k.settings, *k.timing, k.date});
        }
    }
    return out;
}

} // namespace dtf::ui
