// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/ArenaPanel.h"

#include "core/mission/MissionRules.h"
#include "core/mission/WallPainting.h"
#include "ui/arena/ArenaItem.h"
#include "ui/document/MissionDocument.h"
#include "ui/editor/ArenaScene.h"
#include "ui/editor/EditMissionPart.h"
#include "ui/editor/EditSubMissions.h"
#include "ui/editor/RenameMission.h"
#include "ui/editor/WallTimeline.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace dtf::ui {

namespace {

/// The grey levels offered by name; any other level is set with the spin box.
struct NamedGrey {
    const char* name;
    double grey;
};
constexpr NamedGrey kGreys[] = {
    {"white", 1.0}, {"light grey", 0.75}, {"grey (as the floor)", 0.5}, {"dark grey", 0.25}, {"black", 0.0}};

QString greyName(double g) {
    if (g == 1.0 || g == 0.75 || g == 0.25 || g == 0.0) {
        return QString::fromLatin1(g == 1.0    ? "white"
                                   : g == 0.75 ? "light grey"
                                   : g == 0.25 ? "dark grey"
                                               : "black");
    }
    return g == 0.5 ? QStringLiteral("grey") : QStringLiteral("grey %1").arg(g, 0, 'f', 2);
}

QString kindName(const sim::FloorPatch& p) {
    switch (p.kind()) {
    case sim::FloorPatch::Kind::Disc:
        return QStringLiteral("disc");
    case sim::FloorPatch::Kind::HalfPlane:
        return QStringLiteral("half-plane");
    case sim::FloorPatch::Kind::Polygon:
        break;
    }
    return p.isRectangle() ? QStringLiteral("rectangle") : QStringLiteral("polygon");
}

/// "9–16" for a run of blocks, "1, 3, 9–16" otherwise (1-based, as the editor shows blocks).
QString blockList(const std::set<int>& blocks) {
    QStringList parts;
    for (auto it = blocks.begin(); it != blocks.end();) {
        int first = *it, last = *it;
        for (++it; it != blocks.end() && *it == last + 1; ++it) {
            last = *it;
        }
        parts << (first == last ? QString::number(first + 1)
                                : QStringLiteral("%1–%2").arg(first + 1).arg(last + 1));
    }
    return parts.join(QStringLiteral(", "));
}

QString seconds(double t) {
    return QString::number(t, 'f', std::abs(t - std::round(t)) < 1e-9 ? 0 : 1);
}

QDoubleSpinBox* timeSpin() {
    auto* s = new QDoubleSpinBox;
    s->setRange(0.0, 100000.0);
    s->setDecimals(1);
    s->setSingleStep(1.0);
    s->setSuffix(QStringLiteral(" s"));
    s->setKeyboardTracking(false); // a value when the user is done typing, not at every digit
    return s;
}

} // namespace

ArenaPanel::ArenaPanel(ArenaScene* scene, WallTimeline* timeline, QWidget* parent)
    : QWidget(parent), scene_(scene), timeline_(timeline) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 4, 0);

    // The mission.
    auto* missionBox = new QGroupBox(tr("Mission"));
    auto* missionForm = new QFormLayout(missionBox);
    w_.missionName = new QLineEdit;
    w_.missionDescription = new QLineEdit;
    missionForm->addRow(tr("Name:"), w_.missionName);
    missionForm->addRow(tr("About:"), w_.missionDescription);
    layout->addWidget(missionBox);
    const auto renamed = [this] {
        if (!updating_ && document_ != nullptr) {
            renameMission(w_.missionName->text(), w_.missionDescription->text());
        }
    };
    connect(w_.missionName, &QLineEdit::editingFinished, this, renamed);
    connect(w_.missionDescription, &QLineEdit::editingFinished, this, renamed);

    // The floor patches.
    auto* floorBox = new QGroupBox(tr("Floor patches (the features' landmarks)"));
    auto* floorLayout = new QVBoxLayout(floorBox);
    w_.patches = new QListWidget;
    w_.patches->setMinimumHeight(90);
    w_.patches->setMaximumHeight(130);
    floorLayout->addWidget(w_.patches);
    const auto button = [](const QString& text, const QString& tip) {
        auto* b = new QPushButton(text);
        b->setToolTip(tip);
        return b;
    };
    w_.addDisc = button(tr("Disc"), tr("Draw a new disc: press at its centre, drag its radius"));
    w_.addRectangle =
        button(tr("Rectangle"), tr("Draw a new rectangle: press at a corner, drag to the other"));
    w_.addPolygon = button(tr("Polygon"), tr("Draw a new polygon: click its corners, double-click to close"));
    w_.up = button(tr("Up"), tr("Earlier in the list: painted under the patches after it"));
    w_.down = button(tr("Down"), tr("Later in the list: painted over the patches before it"));
    w_.remove = button(tr("Delete"), tr("Delete the selected patch (Delete)"));
    auto* addRow = new QHBoxLayout;
    addRow->addWidget(new QLabel(tr("Add:")));
    for (QPushButton* b : {w_.addDisc, w_.addRectangle, w_.addPolygon}) {
        addRow->addWidget(b);
    }
    floorLayout->addLayout(addRow);
    auto* orderRow = new QHBoxLayout;
    for (QPushButton* b : {w_.up, w_.down, w_.remove}) {
        orderRow->addWidget(b);
    }
    floorLayout->addLayout(orderRow);
    auto* patchForm = new QFormLayout;
    w_.patchName = new QLineEdit;
    w_.patchColour = new QComboBox;
    for (const NamedGrey& g : kGreys) {
        w_.patchColour->addItem(tr(g.name), g.grey);
    }
    w_.patchColour->addItem(tr("other level"), -1.0);
    w_.patchGrey = new QDoubleSpinBox;
    w_.patchGrey->setRange(0.0, 1.0);
    w_.patchGrey->setSingleStep(0.05);
    w_.patchGrey->setDecimals(2);
    w_.patchGrey->setKeyboardTracking(false);
    w_.patchGrey->setToolTip(tr("The grey level the ground sensor reads: 0 black, 0.5 the floor, 1 white"));
    auto* colourRow = new QHBoxLayout;
    colourRow->addWidget(w_.patchColour, 1);
    colourRow->addWidget(w_.patchGrey);
    patchForm->addRow(tr("Name:"), w_.patchName);
    patchForm->addRow(tr("Colour:"), colourRow);
    floorLayout->addLayout(patchForm);
    layout->addWidget(floorBox);
    connect(w_.addDisc, &QPushButton::clicked, this, [this] { drawPatch(PatchKind::Disc); });
    connect(w_.addRectangle, &QPushButton::clicked, this, [this] { drawPatch(PatchKind::Rectangle); });
    connect(w_.addPolygon, &QPushButton::clicked, this, [this] { drawPatch(PatchKind::Polygon); });
    connect(w_.up, &QPushButton::clicked, this, [this] { movePatch(scene_->selectedPatch(), -1); });
    connect(w_.down, &QPushButton::clicked, this, [this] { movePatch(scene_->selectedPatch(), +1); });
    connect(w_.remove, &QPushButton::clicked, this, [this] { deletePatch(scene_->selectedPatch()); });
    connect(scene_, &ArenaScene::deletePatchRequested, this,
            [this] { deletePatch(scene_->selectedPatch()); });
    connect(w_.patches, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!updating_) {
            scene_->selectPatch(row);
        }
    });
    connect(w_.patchName, &QLineEdit::editingFinished, this, [this] {
        if (!updating_) {
            renamePatch(scene_->selectedPatch(), w_.patchName->text());
        }
    });
    connect(w_.patchColour, &QComboBox::activated, this, [this](int i) {
        const double g = w_.patchColour->itemData(i).toDouble();
        if (!updating_ && g >= 0.0) {
            setPatchGrey(scene_->selectedPatch(), g);
        }
    });
    connect(w_.patchGrey, &QDoubleSpinBox::valueChanged, this, [this](double g) {
        if (!updating_) {
            setPatchGrey(scene_->selectedPatch(), g);
        }
    });

    // The walls.
    auto* wallBox = new QGroupBox(tr("Walls"));
    auto* wallLayout = new QVBoxLayout(wallBox);
    w_.blocks = new QLabel;
    w_.blocks->setWordWrap(true);
    wallLayout->addWidget(w_.blocks);
    auto* paintRow = new QHBoxLayout;
    w_.wallColour = new QComboBox;
    for (sim::Colour c : {sim::Colour::Blue, sim::Colour::Red, sim::Colour::Green, sim::Colour::Yellow,
                          sim::Colour::Magenta, sim::Colour::Cyan, sim::Colour::Off}) {
        w_.wallColour->addItem(QString::fromUtf8(sim::colourName(c).data()), static_cast<int>(c));
    }
    w_.wallFrom = timeSpin();
    w_.wallFrom->setToolTip(tr("From this time on (the timeline's time)"));
    w_.paint =
        button(tr("Set"), tr("The selected blocks show this colour from this time to the end of the run"));
    w_.allBlocks = button(tr("All"), tr("Select every block"));
    paintRow->addWidget(w_.allBlocks);
    paintRow->addWidget(w_.wallColour, 1);
    paintRow->addWidget(new QLabel(tr("from")));
    paintRow->addWidget(w_.wallFrom);
    paintRow->addWidget(w_.paint);
    wallLayout->addLayout(paintRow);
    layout->addWidget(wallBox);
    connect(w_.allBlocks, &QPushButton::clicked, this, [this] {
        std::set<int> all;
        for (int b = 0; document_ != nullptr && b < static_cast<int>(document_->arena().blocks().size());
             ++b) {
            all.insert(b);
        }
        scene_->selectBlocks(all);
    });
    connect(w_.paint, &QPushButton::clicked, this, [this] {
        paintBlocks(scene_->selectedBlocks(), w_.wallFrom->value(),
                    static_cast<sim::Colour>(w_.wallColour->currentData().toInt()));
    });
    connect(w_.wallFrom, &QDoubleSpinBox::valueChanged, this, [this](double t) {
        if (!updating_) {
            timeline_->setTime(t);
        }
    });
    connect(timeline_, &WallTimeline::timeChanged, this, [this](double t) {
        const QSignalBlocker block(w_.wallFrom);
        w_.wallFrom->setValue(t);
        scene_->setTime(t);
    });
    connect(timeline_, &WallTimeline::changeDragged, this,
            [this](double from, double to, int gesture) { moveWallChange(from, to, gesture); });
    connect(scene_, &ArenaScene::blockSelectionChanged, this, [this] { refreshBlocks(); });

    // The start.
    auto* startBox = new QGroupBox(tr("Start"));
    auto* startLayout = new QVBoxLayout(startBox);
    w_.startKind = new QComboBox;
    w_.startKind->addItem(tr("uniform in the arena"), static_cast<int>(StartKind::Uniform));
    w_.startKind->addItem(tr("in a disc (draw it)"), static_cast<int>(StartKind::Disc));
    w_.startKind->addItem(tr("in a polygon (draw it)"), static_cast<int>(StartKind::Polygon));
    w_.startKind->addItem(tr("fixed poses (drag them)"), static_cast<int>(StartKind::Fixed));
    w_.editStart = button(tr("Edit region"), tr("Select the start region to move or reshape it"));
    w_.startText = new QLabel;
    w_.startText->setWordWrap(true);
    auto* startRow = new QHBoxLayout;
    startRow->addWidget(w_.startKind, 1);
    startRow->addWidget(w_.editStart);
    startLayout->addLayout(startRow);
    startLayout->addWidget(w_.startText);
    layout->addWidget(startBox);
    connect(w_.startKind, &QComboBox::activated, this,
            [this](int i) { setStartKind(static_cast<StartKind>(w_.startKind->itemData(i).toInt())); });
    connect(w_.editStart, &QPushButton::clicked, this, [this] { scene_->selectStartRegion(true); });

    // The sub-missions.
    auto* subBox = new QGroupBox(tr("Sub-missions"));
    auto* subForm = new QFormLayout(subBox);
    w_.subMissionCount = new QSpinBox;
    w_.subMissionCount->setRange(1, 2);
    w_.subMissionCount->setToolTip(tr("One, or two in sequence as in the paper"));
    subForm->addRow(tr("How many:"), w_.subMissionCount);
    for (int k = 0; k < 2; ++k) {
        w_.label[k] = new QLineEdit;
        w_.label[k]->setMaximumWidth(60);
        w_.description[k] = new QLineEdit;
        w_.end[k] = timeSpin();
        auto* row = new QHBoxLayout;
        row->addWidget(w_.label[k]);
        row->addWidget(new QLabel(tr("ends at")));
        row->addWidget(w_.end[k]);
        subForm->addRow(tr("%1:").arg(k + 1), row);
        subForm->addRow(QString(), w_.description[k]);
        const auto edited = [this, k] {
            if (!updating_ && document_ != nullptr && k < document_->subMissionCount()) {
                setSubMission(k, w_.label[k]->text(), w_.description[k]->text(), w_.end[k]->value());
            }
        };
        connect(w_.label[k], &QLineEdit::editingFinished, this, edited);
        connect(w_.description[k], &QLineEdit::editingFinished, this, edited);
        connect(w_.end[k], &QDoubleSpinBox::valueChanged, this, edited);
    }
    connect(w_.subMissionCount, &QSpinBox::valueChanged, this, [this](int n) {
        if (!updating_) {
            setSubMissionCount(n);
        }
    });
    layout->addWidget(subBox);
    layout->addStretch(1);

    connect(scene_, &ArenaScene::patchSelectionChanged, this, [this](int) {
        const QSignalBlocker block(w_.patches);
        w_.patches->setCurrentRow(scene_->selectedPatch());
        refreshPatchProperties();
    });
    connect(scene_, &ArenaScene::toolChanged, this, [this](ArenaScene::Tool tool) {
        if (tool == ArenaScene::Tool::Select && drawing_ != Drawing::Nothing) {
            drawing_ = Drawing::Nothing; // cancelled
            refreshStart();
        }
    });
    connect(scene_, &ArenaScene::regionDrawn, this, [this](const core::Region& region) {
        if (scene_->mode() != ArenaScene::Mode::Arena) {
            return; // a scatter of the demonstrations' mode
        }
        const Drawing what = std::exchange(drawing_, Drawing::Nothing);
        scene_->setTool(ArenaScene::Tool::Select);
        if (what == Drawing::Patch) {
            addPatch(region, drawingKind_);
        } else if (what == Drawing::StartRegion) {
            setStartRegion(
                region.polygon.empty()
                    ? sim::FloorPatch::disc({}, region.centre, region.radius, sim::FloorPatch::kWhite)
                    : sim::FloorPatch::polygon({}, region.polygon, sim::FloorPatch::kWhite));
        }
    });
    setDocument(nullptr);
}

void ArenaPanel::setDocument(MissionDocument* document) {
    if (document_ != nullptr) {
        disconnect(document_, nullptr, this, nullptr);
    }
    document_ = document;
    drawing_ = Drawing::Nothing;
    if (document_ != nullptr) {
        connect(document_, &MissionDocument::floorChanged, this, [this] { refreshPatches(); });
        connect(document_, &MissionDocument::wallsChanged, this,
                [this] { timeline_->setMission(document_->mission()); });
        connect(document_, &MissionDocument::startChanged, this, [this] { refreshStart(); });
        connect(document_, &MissionDocument::subMissionsChanged, this, [this] { refreshSubMissions(); });
        connect(document_, &MissionDocument::titleChanged, this, [this] { refreshSubMissions(); });
        connect(document_, &QObject::destroyed, this, [this] { setDocument(nullptr); });
        timeline_->setMission(document_->mission());
    }
    setEnabled(document_ != nullptr);
    refreshPatches();
    refreshBlocks();
    refreshStart();
    refreshSubMissions();
}

void ArenaPanel::refused(const QString& text) {
    emit statusMessage(text, 0);
}

void ArenaPanel::refreshPatches() {
    const QSignalBlocker block(w_.patches);
    // Rows changed in place: a list cleared and filled again on every mouse move of a drag would lay the
    // whole panel out again each time.
    const auto& floor = document_ != nullptr ? document_->mission().floor : std::vector<sim::FloorPatch>{};
    while (w_.patches->count() > static_cast<int>(floor.size())) {
        delete w_.patches->takeItem(w_.patches->count() - 1);
    }
    for (std::size_t i = 0; i < floor.size(); ++i) {
        const QString text =
            QStringLiteral("%1  %2 — %3, %4")
                .arg(i + 1)
                .arg(QString::fromStdString(floor[i].name()), kindName(floor[i]), greyName(floor[i].grey()));
        if (static_cast<int>(i) < w_.patches->count()) {
            if (QListWidgetItem* item = w_.patches->item(static_cast<int>(i)); item->text() != text) {
                item->setText(text);
            }
        } else {
            w_.patches->addItem(text);
        }
    }
    if (w_.patches->currentRow() != scene_->selectedPatch()) {
        w_.patches->setCurrentRow(scene_->selectedPatch());
    }
    refreshPatchProperties();
}

void ArenaPanel::refreshPatchProperties() {
    updating_ = true;
    const int i = scene_->selectedPatch();
    const bool has =
        document_ != nullptr && i >= 0 && i < static_cast<int>(document_->mission().floor.size());
    for (QWidget* w :
         std::initializer_list<QWidget*>{w_.patchName, w_.patchColour, w_.patchGrey, w_.remove}) {
        w->setEnabled(has);
    }
    w_.up->setEnabled(has && i > 0);
    w_.down->setEnabled(has && i + 1 < static_cast<int>(document_->mission().floor.size()));
    if (has) {
        const sim::FloorPatch& p = document_->mission().floor[static_cast<std::size_t>(i)];
        if (const QString name = QString::fromStdString(p.name()); w_.patchName->text() != name) {
            w_.patchName->setText(name);
        }
        const int named = w_.patchColour->findData(p.grey());
        w_.patchColour->setCurrentIndex(named >= 0 ? named : w_.patchColour->count() - 1);
        if (w_.patchGrey->value() != p.grey()) { // a spin box set to its own value still repaints
            w_.patchGrey->setValue(p.grey());
        }
    } else {
        w_.patchName->clear();
    }
    updating_ = false;
}

void ArenaPanel::refreshBlocks() {
    const std::set<int>& b = scene_->selectedBlocks();
    w_.blocks->setText(
        b.empty() ? tr("No block selected: click one on the ring, Shift-click for a range, Ctrl-click "
                       "for one more, or drag a band over the ring.")
                  : tr("%n block(s) selected: %1", nullptr, static_cast<int>(b.size())).arg(blockList(b)));
    w_.paint->setEnabled(!b.empty());
    timeline_->setSelectedBlocks(b);
}

void ArenaPanel::refreshStart() {
    updating_ = true;
    StartKind kind = StartKind::Uniform;
    QString text = tr("Each robot at a random place in the arena.");
    if (document_ != nullptr) {
        const sim::StartDistribution& s = document_->mission().start;
        if (s.isFixed()) {
            kind = StartKind::Fixed;
            text = tr("The robots start at the poses drawn faintly: drag one to move it.");
        } else if (s.region()) {
            kind = s.region()->kind() == sim::FloorPatch::Kind::Disc ? StartKind::Disc : StartKind::Polygon;
            text = tr("Each robot at a random place in the region drawn faintly.");
        }
    }
    if (drawing_ == Drawing::StartRegion) {
        // The region being drawn is shown as chosen, not the start it will replace.
        kind = drawingStart_;
        text = kind == StartKind::Disc
                   ? tr("Draw the start disc: press at its centre, drag its radius.")
                   : tr("Draw the start polygon: click its corners, double-click to close.");
    }
    w_.startKind->setCurrentIndex(w_.startKind->findData(static_cast<int>(kind)));
    w_.editStart->setEnabled(kind == StartKind::Disc || kind == StartKind::Polygon);
    w_.startText->setText(text);
    updating_ = false;
}

void ArenaPanel::refreshSubMissions() {
    updating_ = true;
    const int n = document_ != nullptr ? document_->subMissionCount() : 0;
    w_.subMissionCount->setValue(std::max(1, n));
    for (int k = 0; k < 2; ++k) {
        const bool has = k < n;
        for (QWidget* w : std::initializer_list<QWidget*>{w_.label[k], w_.description[k], w_.end[k]}) {
            w->setEnabled(has);
        }
        if (has) {
            const core::SubMission& s = document_->mission().subMissions[static_cast<std::size_t>(k)];
            w_.label[k]->setText(QString::fromStdString(s.label));
            w_.description[k]->setText(QString::fromStdString(s.description));
            w_.end[k]->setValue(s.end);
        } else {
            w_.label[k]->clear();
            w_.description[k]->clear();
        }
    }
    if (document_ != nullptr) {
        w_.missionName->setText(QString::fromStdString(document_->mission().name));
        w_.missionDescription->setText(QString::fromStdString(document_->mission().description));
        w_.wallFrom->setMaximum(document_->mission().duration);
        timeline_->setMission(document_->mission());
    }
    updating_ = false;
}

void ArenaPanel::drawPatch(PatchKind kind) {
    if (document_ == nullptr) {
        return;
    }
    drawing_ = Drawing::Patch;
    drawingKind_ = kind;
    scene_->setTool(kind == PatchKind::Disc        ? ArenaScene::Tool::DrawDisc
                    : kind == PatchKind::Rectangle ? ArenaScene::Tool::DrawRectangle
                                                   : ArenaScene::Tool::DrawPolygon);
}

bool ArenaPanel::addPatch(const core::Region& region, PatchKind kind) {
    if (document_ == nullptr) {
        return false;
    }
    const std::size_t n = document_->mission().floor.size() + 1;
    try {
        if (kind == PatchKind::Disc) {
            return addPatch(sim::FloorPatch::disc("disc " + std::to_string(n), region.centre, region.radius,
                                                  sim::FloorPatch::kWhite));
        }
        if (kind == PatchKind::Rectangle) {
            sim::Vec2 lo = region.polygon.at(0), hi = lo;
            for (const sim::Vec2& p : region.polygon) {
                lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
                hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
            }
            return addPatch(sim::FloorPatch::rectangle("rectangle " + std::to_string(n), (lo + hi) * 0.5,
                                                       hi - lo, 0.0, 0.75));
        }
        return addPatch(sim::FloorPatch::polygon("polygon " + std::to_string(n), region.polygon,
                                                 sim::FloorPatch::kBlack));
    } catch (const std::invalid_argument& e) {
        refused(tr("Not added: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
}

bool ArenaPanel::addPatch(sim::FloorPatch patch) {
    if (document_ == nullptr) {
        return false;
    }
    std::vector<sim::FloorPatch> floor = document_->mission().floor;
    floor.push_back(std::move(patch));
    const std::size_t i = floor.size() - 1;
    if (const auto breach = core::patchBreach(document_->arena(), floor[i])) {
        refused(tr("Not added: %1 %2")
                    .arg(QString::fromStdString(core::patchTitle(floor, i)),
                         QString::fromStdString(breach->problem)));
        return false;
    }
    const QString title = QString::fromStdString(core::patchTitle(floor, i));
    document_->undoStack()->push(new EditFloor(document_, std::move(floor), tr("Add %1").arg(title)));
    scene_->selectPatch(static_cast<int>(i));
    emit statusMessage(tr("Added %1: drag it to move it, its handles to shape it").arg(title), 4000);
    return true;
}

bool ArenaPanel::reshapePatch(int index, sim::FloorPatch patch, const QString& text) {
    if (document_ == nullptr || index < 0 || index >= static_cast<int>(document_->mission().floor.size())) {
        return false;
    }
    std::vector<sim::FloorPatch> floor = document_->mission().floor;
    floor[static_cast<std::size_t>(index)] = std::move(patch);
    if (const auto breach = core::patchBreach(document_->arena(), floor[static_cast<std::size_t>(index)])) {
        refused(QString::fromStdString(core::patchTitle(floor, static_cast<std::size_t>(index)) + " " +
                                       breach->problem));
        return false;
    }
    auto command = std::make_unique<EditFloor>(document_, std::move(floor), text);
    if (command->changesAnything()) {
        document_->undoStack()->push(command.release());
    }
    return true;
}

void ArenaPanel::deletePatch(int index) {
    if (document_ == nullptr || index < 0 || index >= static_cast<int>(document_->mission().floor.size())) {
        return;
    }
    std::vector<sim::FloorPatch> floor = document_->mission().floor;
    const QString title = QString::fromStdString(core::patchTitle(floor, static_cast<std::size_t>(index)));
    floor.erase(floor.begin() + index);
    scene_->selectPatch(-1);
    document_->undoStack()->push(new EditFloor(document_, std::move(floor), tr("Delete %1").arg(title)));
}

void ArenaPanel::movePatch(int index, int by) {
    if (document_ == nullptr) {
        return;
    }
    std::vector<sim::FloorPatch> floor = document_->mission().floor;
    const int to = index + by;
    if (index < 0 || index >= static_cast<int>(floor.size()) || to < 0 ||
        to >= static_cast<int>(floor.size())) {
        return;
    }
    const QString title = QString::fromStdString(core::patchTitle(floor, static_cast<std::size_t>(index)));
    std::swap(floor[static_cast<std::size_t>(index)], floor[static_cast<std::size_t>(to)]);
    document_->undoStack()->push(
        new EditFloor(document_, std::move(floor), tr("Move %1 to place %2").arg(title).arg(to + 1)));
    scene_->selectPatch(to);
}

bool ArenaPanel::renamePatch(int index, const QString& name) {
    if (document_ == nullptr || index < 0 || index >= static_cast<int>(document_->mission().floor.size())) {
        return false;
    }
    std::vector<sim::FloorPatch> floor = document_->mission().floor;
    const QString title = QString::fromStdString(core::patchTitle(floor, static_cast<std::size_t>(index)));
    floor[static_cast<std::size_t>(index)].setName(name.trimmed().toStdString());
    auto command = std::make_unique<EditFloor>(document_, std::move(floor),
                                               tr("Rename %1 to %2").arg(title, name.trimmed()));
    if (command->changesAnything()) {
        document_->undoStack()->push(command.release());
    }
    return true;
}

bool ArenaPanel::setPatchGrey(int index, double grey) {
    if (document_ == nullptr || index < 0 || index >= static_cast<int>(document_->mission().floor.size())) {
        return false;
    }
    if (!(grey >= 0.0 && grey <= 1.0)) {
        refused(tr("%1: a grey level is in [0, 1], not %2")
                    .arg(QString::fromStdString(
                        core::patchTitle(document_->mission().floor, static_cast<std::size_t>(index))))
                    .arg(grey));
        return false;
    }
    std::vector<sim::FloorPatch> floor = document_->mission().floor;
    const QString title = QString::fromStdString(core::patchTitle(floor, static_cast<std::size_t>(index)));
    floor[static_cast<std::size_t>(index)].setGrey(grey);
    auto command = std::make_unique<EditFloor>(document_, std::move(floor),
                                               tr("Colour %1 %2").arg(title, greyName(grey)));
    if (command->changesAnything()) {
        document_->undoStack()->push(command.release());
    }
    return true;
}

bool ArenaPanel::paintBlocks(const std::set<int>& blocks, double from, sim::Colour colour) {
    if (document_ == nullptr) {
        return false;
    }
    const int count = static_cast<int>(document_->arena().blocks().size());
    if (blocks.empty()) {
        refused(tr("No wall block selected: click one on the ring first"));
        return false;
    }
    for (int b : blocks) {
        if (b < 0 || b >= count) {
            refused(tr("block %1: the arena has blocks 1 to %2").arg(b + 1).arg(count));
            return false;
        }
    }
    const double duration = document_->mission().duration;
    if (!(from >= 0.0 && from < duration)) {
        refused(tr("blocks %1: a colour from %2 s never shows: the mission ends at %3 s")
                    .arg(blockList(blocks), seconds(from), seconds(duration)));
        return false;
    }
    from = std::round(from * 10.0) / 10.0; // whole control steps
    auto command = std::make_unique<EditWalls>(
        document_,
        core::paintedWalls(document_->mission().walls, {blocks.begin(), blocks.end()}, from, colour, count),
        tr("Blocks %1 %2 from %3 s")
            .arg(blockList(blocks), QString::fromUtf8(sim::colourName(colour).data()), seconds(from)));
    if (command->changesAnything()) {
        document_->undoStack()->push(command.release());
    }
    return true;
}

bool ArenaPanel::moveWallChange(double from, double to, int gesture) {
    if (document_ == nullptr) {
        return false;
    }
    if (gesture == 0 || gesture != wallGesture_) {
        wallGesture_ = gesture;
        wallsAtDragStart_ = document_->mission().walls;
    }
    const std::vector<double> times = core::wallChangeTimes(wallsAtDragStart_);
    if (from <= 0.0 || std::find(times.begin(), times.end(), from) == times.end()) {
        refused(from <= 0.0 ? tr("The colours at 0 s begin the run: they do not move")
                            : tr("No wall change at %1 s").arg(seconds(from)));
        return false;
    }
    // Between the changes either side of it (a change that passed another would be another schedule),
    // after 0 s and within the run.
    const auto at = std::find(times.begin(), times.end(), from);
    const double lower = at == times.begin() ? 0.0 : *(at - 1);
    // A change at the mission's end would never show: the last one may be at its last control step.
    const double upper = at + 1 == times.end() ? document_->mission().duration : *(at + 1);
    const double wanted = std::round(to * 10.0) / 10.0;
    double allowed = std::clamp(wanted, lower + 0.1, upper - 0.1);
    allowed = std::round(allowed * 10.0) / 10.0;
    QString why;
    if (allowed != wanted) {
        why = wanted <= lower
                  ? (lower > 0.0 ? tr("the wall change at %1 s stops before the change at %2 s")
                                       .arg(seconds(from), seconds(lower))
                                 : tr("the wall change at %1 s stays after 0 s").arg(seconds(from)))
              : at + 1 == times.end()
                  ? tr("the wall change at %1 s stops at %2 s, the last step before the end of the mission "
                       "(%3 s)")
                        .arg(seconds(from), seconds(allowed), seconds(document_->mission().duration))
                  : tr("the wall change at %1 s stops before the change at %2 s")
                        .arg(seconds(from), seconds(upper));
    }
    auto command = std::make_unique<EditWalls>(
        document_, core::movedWallChange(wallsAtDragStart_, from, allowed),
        tr("Move the wall change at %1 s to %2 s").arg(seconds(from), seconds(allowed)), gesture);
    if (command->changesAnything()) {
        document_->undoStack()->push(command.release());
    }
    timeline_->setTime(allowed);
    emit statusMessage(why.isEmpty() ? tr("wall change at %1 s").arg(seconds(allowed)) : why, 0);
    return why.isEmpty();
}

void ArenaPanel::setStartKind(StartKind kind) {
    if (document_ == nullptr) {
        return;
    }
    if (kind == StartKind::Uniform || kind == StartKind::Fixed) {
        // A region being drawn is no longer wanted.
        drawing_ = Drawing::Nothing;
        if (scene_->tool() != ArenaScene::Tool::Select) {
            scene_->setTool(ArenaScene::Tool::Select);
        }
    }
    switch (kind) {
    case StartKind::Uniform: {
        auto command = std::make_unique<EditStart>(document_, sim::StartDistribution::uniform(),
                                                   tr("Start uniform in the arena"));
        if (command->changesAnything()) {
            document_->undoStack()->push(command.release());
        }
        break;
    }
    case StartKind::Fixed: {
        std::vector<sim::Pose> poses;
        for (const sim::Vec2& p : core::centredGrid(core::Mission::kRobots)) {
            poses.push_back({p, 0.0});
        }
        auto command = std::make_unique<EditStart>(document_, sim::StartDistribution::fixed(poses),
                                                   tr("Start at fixed poses"));
        if (command->changesAnything()) {
            document_->undoStack()->push(command.release());
        }
        break;
    }
    case StartKind::Disc:
    case StartKind::Polygon:
        drawing_ = Drawing::StartRegion;
        drawingStart_ = kind;
        scene_->setTool(kind == StartKind::Disc ? ArenaScene::Tool::DrawDisc : ArenaScene::Tool::DrawPolygon);
        break;
    }
    refreshStart();
}

bool ArenaPanel::setStartRegion(const sim::FloorPatch& region) {
    if (document_ == nullptr) {
        return false;
    }
    const sim::StartDistribution start = sim::StartDistribution::uniformIn(region);
    if (const auto breach = core::startBreach(document_->arena(), start)) {
        refused(tr("Start region refused: it %1").arg(QString::fromStdString(breach->problem)));
        refreshStart();
        return false;
    }
    document_->undoStack()->push(new EditStart(
        document_, start,
        region.kind() == sim::FloorPatch::Kind::Disc ? tr("Start in a disc") : tr("Start in a polygon")));
    return true;
}

bool ArenaPanel::editSubMissions(std::vector<core::SubMission> subs, double duration, const QString& text,
                                 int edited) {
    core::Mission candidate = document_->mission();
    candidate.subMissions = subs;
    candidate.duration = duration;
    // The sub-mission just edited is named first: a label taken from the other one is this one's fault.
    std::optional<std::pair<std::size_t, core::RuleBreach>> breach;
    if (edited >= 0 && edited < static_cast<int>(subs.size())) {
        if (auto b = core::subMissionBreach(candidate, static_cast<std::size_t>(edited))) {
            breach = std::pair{static_cast<std::size_t>(edited), *b};
        }
    }
    if (!breach) {
        breach = core::subMissionsBreach(candidate);
    }
    if (breach) {
        const auto& [k, b] = *breach;
        refused(tr("sub-mission %1 (%2): %3 %4")
                    .arg(k + 1)
                    .arg(QString::fromStdString(subs[k].label), QString::fromStdString(b.field),
                         QString::fromStdString(b.problem)));
        refreshSubMissions();
        return false;
    }
    if (!(duration >= 0.1 && duration <= 1e5)) {
        refused(tr("the mission's duration must be in [0.1, 100000] seconds, not %1").arg(duration));
        refreshSubMissions();
        return false;
    }
    document_->undoStack()->push(new EditSubMissions(document_, std::move(subs), duration, text));
    return true;
}

bool ArenaPanel::setSubMissionCount(int count) {
    if (document_ == nullptr || count == document_->subMissionCount()) {
        return false;
    }
    if (count < 1 || count > 2) {
        refused(tr("A mission has one sub-mission, or two in sequence; not %1").arg(count));
        refreshSubMissions();
        return false;
    }
    std::vector<core::SubMission> subs = document_->mission().subMissions;
    if (count < static_cast<int>(subs.size())) {
        const QString label = QString::fromStdString(subs.back().label);
        subs.pop_back();
        return editSubMissions(subs, subs.back().end, tr("Remove sub-mission %1").arg(label));
    }
    core::SubMission next;
    for (int n = static_cast<int>(subs.size()) + 1;; ++n) { // a label no sub-mission has
        next.label = std::to_string(n);
        if (std::none_of(subs.begin(), subs.end(),
                         [&](const core::SubMission& s) { return s.label == next.label; })) {
            break;
        }
    }
    next.end = std::round((document_->mission().duration + 60.0) * 10.0) / 10.0;
    next.demonstrations.push_back({core::centredGrid(core::Mission::kRobots), "drawn in DTF Studio"});
    const double duration = next.end;
    const QString label = QString::fromStdString(next.label);
    subs.push_back(std::move(next));
    return editSubMissions(subs, duration, tr("Add sub-mission %1").arg(label));
}

bool ArenaPanel::setSubMission(int k, const QString& label, const QString& description, double end) {
    if (document_ == nullptr || k < 0 || k >= document_->subMissionCount()) {
        return false;
    }
    std::vector<core::SubMission> subs = document_->mission().subMissions;
    core::SubMission& s = subs[static_cast<std::size_t>(k)];
    const bool last = k + 1 == static_cast<int>(subs.size());
    const core::SubMission before = s;
    s.label = label.trimmed().toStdString();
    s.description = description.trimmed().toStdString();
    s.end = std::round(end * 10.0) / 10.0;
    if (s.label == before.label && s.description == before.description && s.end == before.end) {
        return true;
    }
    // The mission lasts until its last sub-mission ends.
    const double duration = last ? s.end : document_->mission().duration;
    const QString text =
        s.end != before.end
            ? tr("Sub-mission %1 ends at %2 s").arg(QString::fromStdString(s.label), seconds(s.end))
        : s.label != before.label
            ? tr("Rename sub-mission %1 to %2")
                  .arg(QString::fromStdString(before.label), QString::fromStdString(s.label))
            : tr("Describe sub-mission %1").arg(QString::fromStdString(s.label));
    return editSubMissions(subs, duration, text, k);
}

void ArenaPanel::renameMission(const QString& name, const QString& description) {
    if (document_ == nullptr) {
        return;
    }
    const std::string n = name.trimmed().toStdString(), d = description.trimmed().toStdString();
    if (n != document_->mission().name || d != document_->mission().description) {
        document_->undoStack()->push(new RenameMission(document_, n, d));
    }
}

} // namespace dtf::ui
